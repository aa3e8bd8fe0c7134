#include "docksight/calibration/checkerboard_pattern.hpp"

#include <cctype>
#include <cmath>

#include "docksight/io/json_file.hpp"

namespace docksight::core {

namespace {

constexpr const char* kBoardFormat = "docksight-checkerboard";
constexpr int kBoardVersion = 1;
// A white margin wider than a few squares changes nothing for the corner finder.
constexpr double kMaxBorderSquares = 10.0;

}  // namespace

Eigen::Vector3d CheckerboardPattern::corner_m(int index) const {
  return {(index % columns) * square_m, (index / columns) * square_m, 0.0};
}

std::vector<Eigen::Vector3d> CheckerboardPattern::corners_m() const {
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(static_cast<std::size_t>(cornerCount()));
  for (int i = 0; i < cornerCount(); ++i) corners.push_back(corner_m(i));
  return corners;
}

std::optional<std::string> CheckerboardPattern::validate() const {
  if (columns < kMinBoardCorners || rows < kMinBoardCorners || columns > kMaxBoardCorners || rows > kMaxBoardCorners)
    return "a pattern needs " + std::to_string(kMinBoardCorners) + " to " + std::to_string(kMaxBoardCorners) +
           " inner corners a side, got " + patternText();
  const double square_mm = square_m * 1000.0;
  if (!(std::isfinite(square_mm) && square_mm >= kMinSquare_mm && square_mm <= kMaxSquare_mm))
    return "square size must be " + shortNumber(kMinSquare_mm) + " to " + shortNumber(kMaxSquare_mm) + " mm, got " +
           shortNumber(square_mm);
  if (!(std::isfinite(border_squares) && border_squares >= 0.0 && border_squares <= kMaxBorderSquares))
    return "border must be 0 to " + shortNumber(kMaxBorderSquares) + " squares, got " + shortNumber(border_squares);
  return std::nullopt;
}

std::string CheckerboardPattern::patternText() const { return std::to_string(columns) + "x" + std::to_string(rows); }

Result<CheckerboardPattern> checkerboardPatternFrom(const std::string& pattern_text, double square_mm,
                                                    const std::string& option) {
  // COLUMNSxROWS: one to three digits each, around an x or X, spaces allowed around them.
  // (Parsed by hand: std::regex trips the sanitizer build's uninitialised-use warning.)
  const auto digits = [&pattern_text](std::size_t& at, int& value) {
    while (at < pattern_text.size() && std::isspace(static_cast<unsigned char>(pattern_text[at]))) ++at;
    const std::size_t start = at;
    value = 0;
    while (at < pattern_text.size() && std::isdigit(static_cast<unsigned char>(pattern_text[at])) && at - start < 4) {
      value = value * 10 + (pattern_text[at] - '0');
      ++at;
    }
    const std::size_t count = at - start;
    while (at < pattern_text.size() && std::isspace(static_cast<unsigned char>(pattern_text[at]))) ++at;
    return count >= 1 && count <= 3;
  };
  std::size_t at = 0;
  int columns = 0, rows = 0;
  bool well_formed = digits(at, columns) && at < pattern_text.size() && (pattern_text[at] == 'x' || pattern_text[at] == 'X');
  if (well_formed) {
    ++at;
    well_formed = digits(at, rows) && at == pattern_text.size();
  }
  if (!well_formed)
    return Status::error(option + " must be COLUMNSxROWS of inner corners (e.g. 9x6), got '" + pattern_text + "'");
  CheckerboardPattern pattern;
  pattern.columns = columns;
  pattern.rows = rows;
  pattern.square_m = square_mm / 1000.0;
  if (auto why = pattern.validate()) return Status::error(option + ": " + *why);
  return pattern;
}

QJsonObject checkerboardPatternToJson(const CheckerboardPattern& pattern) {
  return QJsonObject{{"format", kBoardFormat},
                     {"version", kBoardVersion},
                     {"columns", pattern.columns},
                     {"rows", pattern.rows},
                     {"square_mm", pattern.square_m * 1000.0},
                     {"border_squares", pattern.border_squares}};
}

Result<CheckerboardPattern> checkerboardPatternFromJson(const QJsonObject& json, const std::string& context) {
  JsonFields fields(json, context);
  if (auto s = fields.rejectUnknownKeys({"format", "version", "columns", "rows", "square_mm", "border_squares"}); !s)
    return s;
  auto format = fields.requiredString("format");
  if (!format) return format.status();
  if (format.value() != kBoardFormat) return fields.fieldError("format", std::string("must be \"") + kBoardFormat + "\"");
  auto version = fields.requiredInt("version", kBoardVersion, kBoardVersion);
  if (!version) return version.status();
  auto columns = fields.requiredInt("columns", kMinBoardCorners, kMaxBoardCorners);
  if (!columns) return columns.status();
  auto rows = fields.requiredInt("rows", kMinBoardCorners, kMaxBoardCorners);
  if (!rows) return rows.status();
  auto square = fields.requiredNumber("square_mm", kMinSquare_mm, kMaxSquare_mm);
  if (!square) return square.status();
  auto border = fields.optionalNumber("border_squares", 1.0, 0.0, kMaxBorderSquares);
  if (!border) return border.status();
  CheckerboardPattern pattern;
  pattern.columns = columns.value();
  pattern.rows = rows.value();
  pattern.square_m = square.value() / 1000.0;
  pattern.border_squares = border.value();
  if (auto why = pattern.validate()) return Status::error(context + ": " + *why);
  return pattern;
}

Status saveCheckerboardPattern(const std::string& path, const CheckerboardPattern& pattern) {
  if (auto why = pattern.validate()) return Status::error(path + ": not saved: " + *why);
  return writeJsonAtomically(path, checkerboardPatternToJson(pattern));
}

Result<CheckerboardPattern> loadCheckerboardPattern(const std::string& path) {
  auto json = readJsonObject(path);
  if (!json) return json.status();
  return checkerboardPatternFromJson(json.value(), path);
}

}  // namespace docksight::core
