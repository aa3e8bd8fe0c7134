#include <charconv>
#include <cmath>

#include "docksight/io/sequence.hpp"
#include "docksight/units.hpp"

namespace docksight::core {

namespace {

std::vector<std::string> truthColumns(const UuvModel& uuv) {
  std::vector<std::string> columns{"frame", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (const auto& led : uuv.leds) {
    columns.push_back(led.id + "_visible");
    columns.push_back(led.id + "_u_px");
    columns.push_back(led.id + "_v_px");
  }
  return columns;
}

}  // namespace

std::optional<double> parseCsvNumber(const std::string& text) {
  double value = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto [ptr, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

Result<std::unique_ptr<TruthCsvWriter>> TruthCsvWriter::create(const std::string& path, const UuvModel& uuv,
                                                               OutputMode mode) {
  auto csv = CsvWriter::create(path, truthColumns(uuv), mode);
  if (!csv) return csv.status();
  std::unique_ptr<TruthCsvWriter> writer(new TruthCsvWriter());
  writer->csv_ = std::move(csv).value();
  writer->led_count_ = uuv.leds.size();
  return writer;
}

Status TruthCsvWriter::write(std::uint64_t frame, const GroundTruth& truth) {
  if (truth.leds.size() != led_count_)
    return Status::error("truth for frame " + std::to_string(frame) + " has " + std::to_string(truth.leds.size()) +
                         " LEDs, the model " + std::to_string(led_count_));
  const Pose& p = truth.pose;
  std::vector<std::string> row{std::to_string(frame),
                               formatNumber(p.position_m.x(), 6),
                               formatNumber(p.position_m.y(), 6),
                               formatNumber(p.position_m.z(), 6),
                               formatNumber(radToDeg(p.roll_rad), 6),
                               formatNumber(radToDeg(p.pitch_rad), 6),
                               formatNumber(radToDeg(p.yaw_rad), 6)};
  for (const auto& led : truth.leds) {
    row.push_back(led.visible ? "1" : "0");
    row.push_back(formatNumber(led.pixel.x(), 4));
    row.push_back(formatNumber(led.pixel.y(), 4));
  }
  return csv_->writeRow(row);
}

Status TruthCsvWriter::flush() { return csv_->flush(); }

Status TruthCsvWriter::finish() { return csv_->finish(); }

Result<std::vector<std::pair<std::uint64_t, GroundTruth>>> readTruthCsv(const std::string& path, const UuvModel& uuv) {
  auto table = readCsv(path);
  if (!table) return table.status();
  return truthFromCsv(table.value(), uuv, path);
}

Result<std::vector<std::pair<std::uint64_t, GroundTruth>>> truthFromCsv(const CsvTable& table, const UuvModel& uuv,
                                                                         const std::string& path) {
  const auto expected = truthColumns(uuv);
  if (table.columns != expected) {
    std::string header;
    for (const auto& c : expected) header += (header.empty() ? "" : ",") + c;
    return Status::error(path + ": header does not match the UUV model; expected " + header);
  }
  std::vector<std::pair<std::uint64_t, GroundTruth>> rows;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& fields = table.rows[r];
    std::vector<double> numbers;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      auto number = parseCsvNumber(fields[c]);
      if (!number)
        return Status::error(path + ": row " + std::to_string(r + 1) + ", column '" + expected[c] +
                             "': not a finite number: '" + fields[c] + "'");
      numbers.push_back(*number);
    }
    if (numbers[0] < 0 || std::floor(numbers[0]) != numbers[0] || numbers[0] > kMaxFrameNumber)
      return Status::error(path + ": row " + std::to_string(r + 1) + ": 'frame' must be a whole number from 0 to " +
                           shortNumber(kMaxFrameNumber));
    GroundTruth truth;
    truth.pose.position_m = {numbers[1], numbers[2], numbers[3]};
    truth.pose.roll_rad = degToRad(numbers[4]);
    truth.pose.pitch_rad = degToRad(numbers[5]);
    truth.pose.yaw_rad = degToRad(numbers[6]);
    for (std::size_t i = 0; i < uuv.leds.size(); ++i) {
      LedTruth led;
      led.led_id = uuv.leds[i].id;
      led.visible = numbers[7 + 3 * i] != 0.0;
      led.pixel = {numbers[8 + 3 * i], numbers[9 + 3 * i]};
      truth.leds.push_back(led);
    }
    rows.emplace_back(static_cast<std::uint64_t>(numbers[0]), std::move(truth));
  }
  return rows;
}

}  // namespace docksight::core
