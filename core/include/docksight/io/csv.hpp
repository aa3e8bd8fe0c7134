#pragma once
// Minimal CSV: comma separated, a header row, no quoting needed for DockSight's own files
// (fields never contain commas; text fields with commas are refused on writing).
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "docksight/status.hpp"

namespace docksight::core {

class CsvWriter final {
 public:
  static Result<std::unique_ptr<CsvWriter>> create(const std::string& path, std::vector<std::string> columns);
  // One row, in column order; values must not contain commas or newlines.
  Status writeRow(const std::vector<std::string>& values);
  Status flush();
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  CsvWriter() = default;
  std::string path_;
  std::ofstream stream_;
  std::vector<std::string> columns_;
};

struct CsvTable final {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  // -1 when absent.
  int columnIndex(const std::string& name) const;
};

// A whole CSV text; every row must have the header's field count. `context` (a file name)
// begins every message.
Result<CsvTable> parseCsv(std::string_view text, const std::string& context);
// Reads a whole CSV file with parseCsv().
Result<CsvTable> readCsv(const std::string& path);
// Formats a double with enough digits to round-trip the precision a format needs.
std::string formatNumber(double value, int decimals = 6);

}  // namespace docksight::core

namespace docksight::core {
// A finite number written by formatNumber (or any plain decimal); empty otherwise.
std::optional<double> parseCsvNumber(const std::string& text);
}  // namespace docksight::core
