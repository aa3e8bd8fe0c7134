// A results CSV as scripts and the regression comparison read it: the CSV parser and the
// number parser on every field. Every finite number a field holds must survive formatNumber
// and parse back within the precision written.
#include <cmath>

#include "docksight/io/csv.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto table = core::parseCsv(fuzz::text(data, size), "results.csv");
  if (!table) return 0;
  for (const auto& name : table.value().columns) (void)table.value().columnIndex(name);
  for (const auto& row : table.value().rows) {
    fuzz::require(row.size() == table.value().columns.size(), "every accepted row has the header's fields");
    for (const auto& field : row) {
      const auto value = core::parseCsvNumber(field);
      if (!value) continue;
      fuzz::require(std::isfinite(*value), "parsed numbers are finite");
      const auto again = core::parseCsvNumber(core::formatNumber(*value));
      fuzz::require(again.has_value(), "a formatted number parses");
      fuzz::require(std::fabs(*again - *value) <= 1e-6 * std::max(1.0, std::fabs(*value)),
                    "a formatted number parses back within its precision");
    }
  }
  return 0;
}
