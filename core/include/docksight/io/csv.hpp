#pragma once
// Minimal CSV: comma separated, a header row, no quoting needed for DockSight's own files
// (fields never contain commas; text fields with commas are refused on writing).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "docksight/io/output_file.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Writes through an OutputFile: the target appears, whole, at finish(); a writer dropped
// before that (an error part-way) leaves an existing file as it was.
class CsvWriter final {
 public:
  // OutputMode::Streaming (recordings): the header and each flushed row are in the file for good.
  static Result<std::unique_ptr<CsvWriter>> create(const std::string& path, std::vector<std::string> columns,
                                                   OutputMode mode = OutputMode::WholeAtEnd);
  // One row, in column order; values must not contain commas or newlines. A row is written
  // whole or not at all.
  Status writeRow(const std::vector<std::string>& values);
  Status flush();
  // Every row written is in the file at its name; no row may follow.
  Status finish();
  const std::vector<std::string>& columns() const { return columns_; }
  std::uint64_t bytesFlushed() const { return file_->bytesFlushed(); }

 private:
  CsvWriter() = default;
  std::unique_ptr<OutputFile> file_;
  std::vector<std::string> columns_;
  std::string line_;  // reused for each row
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
