#pragma once
// Two results CSVs of the same frames compared, to judge a parameter or plugin change on a
// recording: frames only in one, tracker-state disagreements, how far apart the two poses are,
// and per column how many rows differ and by how much. Rows are matched by `frame`.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "docksight/io/csv.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

struct ComparisonOptions final {
  // Columns left out: by default latency_us, which measures the machine, not the pipeline.
  std::vector<std::string> ignored_columns{"latency_us"};
  // Numbers closer than this are equal (0: exactly equal as written).
  double tolerance = 0.0;
};

struct ColumnDifference final {
  std::string column;
  std::size_t rows_differing = 0;
  std::optional<double> max_abs_difference;  // numeric columns only
  std::uint64_t first_frame = 0;             // the first frame where it differs
};

struct StateDisagreement final {
  std::uint64_t frame = 0;
  std::string state_a;
  std::string state_b;
};

struct PoseDifference final {
  std::size_t frames_both_valid = 0;
  std::size_t frames_valid_only_in_a = 0;
  std::size_t frames_valid_only_in_b = 0;
  double mean_position_m = 0.0;       // |position A - position B| over frames both valid
  double max_position_m = 0.0;
  std::uint64_t max_position_frame = 0;
  double max_position_pct_range = 0.0;  // the same relative to A's range
  double max_attitude_deg = 0.0;        // largest roll, pitch or yaw difference, wrapped
};

struct ResultsComparison final {
  std::size_t frames_a = 0;
  std::size_t frames_b = 0;
  std::size_t frames_common = 0;
  std::vector<std::uint64_t> frames_only_in_a;
  std::vector<std::uint64_t> frames_only_in_b;
  std::vector<std::string> columns_only_in_a;
  std::vector<std::string> columns_only_in_b;
  std::size_t columns_compared = 0;
  std::vector<ColumnDifference> differing_columns;  // in file order, only those that differ
  std::vector<StateDisagreement> state_disagreements;
  std::optional<PoseDifference> pose;  // when both files have the pose columns

  // No frame, column or value that differs (columns only in one file count as differences).
  bool identical() const;
};

// `a` and `b` as results CSVs (they need a `frame` column with whole, increasing-or-not but
// unique numbers); `name_a`/`name_b` (file names) begin the messages.
Result<ResultsComparison> compareResults(const CsvTable& a, const CsvTable& b, const ComparisonOptions& options,
                                         const std::string& name_a, const std::string& name_b);

}  // namespace docksight::core
