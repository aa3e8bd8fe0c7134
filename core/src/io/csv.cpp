#include "docksight/io/csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace docksight::core {

Result<std::unique_ptr<CsvWriter>> CsvWriter::create(const std::string& path, std::vector<std::string> columns,
                                                     OutputMode mode) {
  auto file = OutputFile::create(path, mode);
  if (!file) return file.status();
  std::unique_ptr<CsvWriter> writer(new CsvWriter());
  writer->file_ = std::move(file).value();
  writer->columns_ = std::move(columns);
  if (auto s = writer->writeRow(writer->columns_); !s) return s;
  if (mode == OutputMode::Streaming)
    if (auto s = writer->flush(); !s) return s;
  return writer;
}

Status CsvWriter::writeRow(const std::vector<std::string>& values) {
  const std::string& path = file_->path();
  if (values.size() != columns_.size())
    return Status::error(path + ": row has " + std::to_string(values.size()) + " fields, the header " +
                         std::to_string(columns_.size()));
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i].find_first_of(",\n\r") != std::string::npos)
      return Status::error(path + ": field '" + columns_[i] + "' contains a comma or newline");
    if (i) line_ += ',';
    line_ += values[i];
  }
  line_ += '\n';
  return file_->write(line_);
}

Status CsvWriter::flush() { return file_->flush(); }

Status CsvWriter::finish() { return file_->commit(); }

int CsvTable::columnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

Result<CsvTable> parseCsv(std::string_view text, const std::string& context) {
  CsvTable table;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string line(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto fields = splitLine(line);
    if (table.columns.empty()) {
      table.columns = std::move(fields);
      continue;
    }
    if (fields.size() != table.columns.size())
      return Status::error(context + ": line " + std::to_string(line_number) + " has " + std::to_string(fields.size()) +
                           " fields, the header has " + std::to_string(table.columns.size()));
    table.rows.push_back(std::move(fields));
  }
  if (table.columns.empty()) return Status::error(context + ": empty file (no header)");
  return table;
}

Result<CsvTable> readCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::error(path + ": cannot open");
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) return Status::error(path + ": cannot read");
  return parseCsv(contents.str(), path);
}

std::string formatNumber(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // Fixed-point digits for everything a DockSight file normally holds; beyond 1e15 (a
  // user's value refused later, or a far-off frame number) the shortest exact form, which fixed
  // point would not fit in the buffer.
  char buffer[64];
  if (std::fabs(value) < 1.0e15)
    std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 17), value);
  else
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace docksight::core
