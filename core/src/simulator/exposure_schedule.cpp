#include "docksight/simulator/exposure_schedule.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "docksight/units.hpp"

namespace docksight::core {

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

}  // namespace

Result<ExposureSchedule> ExposureSchedule::parse(const std::string& text, const std::string& context, double min_us,
                                                 double max_us) {
  ExposureSchedule schedule;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  while (std::getline(lines, line)) {
    ++line_number;
    line = trimmed(line);
    if (line.empty() || line.front() == '#') continue;
    const std::string where = context + " line " + std::to_string(line_number) + ": ";
    if (!header_seen) {
      if (line != "from_frame,exposure_us")
        return Status::error(where + "the header must be 'from_frame,exposure_us', got '" + line + "'");
      header_seen = true;
      continue;
    }
    const auto comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos)
      return Status::error(where + "expected two fields 'from_frame,exposure_us', got '" + line + "'");
    const std::string frame_text = trimmed(line.substr(0, comma));
    const std::string exposure_text = trimmed(line.substr(comma + 1));
    std::size_t used = 0;
    unsigned long long frame = 0;
    try {
      if (frame_text.empty() || frame_text.front() == '-') throw std::invalid_argument("sign");
      frame = std::stoull(frame_text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != frame_text.size())
      return Status::error(where + "from_frame must be a whole number, got '" + frame_text + "'");
    double exposure = 0.0;
    try {
      exposure = std::stod(exposure_text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != exposure_text.size() || !std::isfinite(exposure))
      return Status::error(where + "exposure_us must be a number, got '" + exposure_text + "'");
    if (exposure < min_us || exposure > max_us)
      return Status::error(where + "exposure_us must be from " + shortNumber(min_us) + " to " + shortNumber(max_us) +
                           " us, got " + shortNumber(exposure));
    if (schedule.steps_.empty() && frame != 0)
      return Status::error(where + "the first step must be from frame 0, got " + frame_text);
    if (!schedule.steps_.empty() && frame <= schedule.steps_.back().from_frame)
      return Status::error(where + "from_frame must increase, got " + frame_text + " after " +
                           std::to_string(schedule.steps_.back().from_frame));
    schedule.steps_.push_back({static_cast<std::size_t>(frame), exposure});
  }
  if (!header_seen) return Status::error(context + ": empty; expected the header 'from_frame,exposure_us'");
  if (schedule.steps_.empty()) return Status::error(context + ": no step after the header");
  return schedule;
}

Result<ExposureSchedule> ExposureSchedule::load(const std::string& path, double min_us, double max_us) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::error("cannot read the exposure schedule " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path, min_us, max_us);
}

double ExposureSchedule::exposureAt_us(std::size_t frame_index) const {
  double exposure = steps_.empty() ? 0.0 : steps_.front().exposure_us;
  for (const ExposureStep& step : steps_) {
    if (step.from_frame > frame_index) break;
    exposure = step.exposure_us;
  }
  return exposure;
}

}  // namespace docksight::core
