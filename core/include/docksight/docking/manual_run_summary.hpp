#pragma once
// The end-of-run summary of a manual docking run: fed every FrameResult of the run in order,
// it gives the time in each tracker state, the pose error against the source's truth, the time
// inside the docking envelope by truth and by the estimate, and whether and when the UUV
// docked. Saved as run_summary.json (format in README.md, "run_summary.json"); a run with no
// frames, no truth or no poses gives nulls where a figure cannot be computed, never an error.
//
//   ManualRunSummary summary(dockingEnvelopeParameterBinder().defaults());
//   for (const FrameResult& result : run) summary.add(result);
//   QJsonObject json = summary.toJson();
//   Status saved = summary.save("/data/trial-3");     // -> /data/trial-3/run_summary.json
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <QJsonObject>

#include "docksight/docking/docking_envelope.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

inline constexpr const char* kRunSummaryFileName = "run_summary.json";
inline constexpr int kRunSummaryFormatVersion = 1;

// Mean, sample standard deviation and largest magnitude of a list of errors.
struct ErrorStatistics final {
  std::size_t count = 0;
  std::optional<double> mean;
  std::optional<double> std_dev;   // n - 1; needs two samples
  std::optional<double> max_abs;
};
ErrorStatistics errorStatisticsOf(const std::vector<double>& errors);

class ManualRunSummary final {
 public:
  explicit ManualRunSummary(DockingEnvelopeSettings envelope);

  // Results in time order. The time until the next result counts for this one's state (the
  // last result counts for the frame period seen before it).
  void add(const FrameResult& result);
  void reset();

  std::size_t frames() const { return frames_; }
  std::optional<double> duration_s() const;
  double timeInState_s(TrackerState state) const;
  std::size_t validPoses() const { return valid_poses_; }
  std::size_t framesWithTruth() const { return frames_with_truth_; }
  ErrorStatistics rangeError_m() const { return errorStatisticsOf(range_error_m_); }
  ErrorStatistics rangeError_pct() const { return errorStatisticsOf(range_error_pct_); }
  const DockingDwell& truthDwell() const { return truth_dwell_; }
  const DockingDwell& estimateDwell() const { return estimate_dwell_; }
  // Docking time relative to the run's first frame.
  std::optional<double> dockedAt_s() const;

  QJsonObject toJson() const;
  // Writes `directory`/run_summary.json (atomically); the directory must exist.
  Status save(const std::string& directory) const;

 private:
  // Adds the time since the previous result to that result's state.
  void closeInterval(std::int64_t timestamp_ns);

  DockingEnvelopeSettings envelope_;
  std::size_t frames_ = 0;
  std::optional<std::int64_t> first_ns_;
  std::optional<std::int64_t> previous_ns_;
  TrackerState previous_state_ = TrackerState::Initializing;
  std::int64_t last_period_ns_ = 0;
  std::array<double, 4> state_ns_{};  // by TrackerState - 1
  std::size_t valid_poses_ = 0;
  std::size_t frames_with_truth_ = 0;
  std::vector<double> range_error_m_;
  std::vector<double> range_error_pct_;
  std::array<std::vector<double>, 5> angle_error_deg_;  // bearing, elevation, roll, pitch, yaw
  DockingDwell truth_dwell_;
  DockingDwell estimate_dwell_;
};

}  // namespace docksight::core
