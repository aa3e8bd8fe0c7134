#pragma once
// A planar checkerboard as calibration sees it: its inner corners (where four squares meet),
// counted as columns x rows the way OpenCV's corner finder counts them, and the square size.
// Board axes: x along the columns, y along the rows (both in the board's plane, origin at the
// first inner corner), z = x cross y, into the board from the printed face. Inner corner
// (column c, row r) sits at (c s, r s, 0); corners are listed row by row, c fastest, the
// order cv::findChessboardCorners returns them in.
//
// board.json, written beside a checkerboard sequence:
//   {"format": "docksight-checkerboard", "version": 1, "columns": 9, "rows": 6,
//    "square_mm": 40.0, "border_squares": 1.0}
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <QJsonObject>

#include "docksight/status.hpp"

namespace docksight::core {

// A corner finder needs at least 3 x 3 inner corners; more than 100 a side is no board a
// diver holds.
inline constexpr int kMinBoardCorners = 3;
inline constexpr int kMaxBoardCorners = 100;
inline constexpr double kMinSquare_mm = 1.0;
inline constexpr double kMaxSquare_mm = 1000.0;

struct CheckerboardPattern final {
  int columns = 9;              // inner corners along board x
  int rows = 6;                 // inner corners along board y
  double square_m = 0.040;      // side of one square
  double border_squares = 1.0;  // white margin around the outer squares, in squares

  int cornerCount() const { return columns * rows; }
  // Board point of inner corner `index` (row-major, column fastest).
  Eigen::Vector3d corner_m(int index) const;
  std::vector<Eigen::Vector3d> corners_m() const;
  // Outer edge of the board (squares and border) in board x and y.
  double minX_m() const { return -(1.0 + border_squares) * square_m; }
  double maxX_m() const { return (columns + border_squares) * square_m; }
  double minY_m() const { return -(1.0 + border_squares) * square_m; }
  double maxY_m() const { return (rows + border_squares) * square_m; }
  Eigen::Vector3d centre_m() const { return {0.5 * (columns - 1) * square_m, 0.5 * (rows - 1) * square_m, 0.0}; }

  // Empty when usable, otherwise the reason (sizes out of range).
  std::optional<std::string> validate() const;
  std::string patternText() const;  // "9x6"
};

// "9x6" (columns x rows of inner corners) and a square size in millimetres, checked.
// `option` names the option in messages ("--pattern").
Result<CheckerboardPattern> checkerboardPatternFrom(const std::string& pattern_text, double square_mm,
                                                    const std::string& option = "--pattern");

QJsonObject checkerboardPatternToJson(const CheckerboardPattern& pattern);
Result<CheckerboardPattern> checkerboardPatternFromJson(const QJsonObject& json, const std::string& context);
Status saveCheckerboardPattern(const std::string& path, const CheckerboardPattern& pattern);
Result<CheckerboardPattern> loadCheckerboardPattern(const std::string& path);

}  // namespace docksight::core
