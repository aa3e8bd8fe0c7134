#include "docksight/docking/manual_run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include <QJsonArray>

#include "docksight/io/json_file.hpp"
#include "docksight/units.hpp"

namespace docksight::core {

namespace {

constexpr std::array<TrackerState, 4> kStates = {TrackerState::Initializing, TrackerState::Acquiring,
                                                 TrackerState::Tracking, TrackerState::Lost};
constexpr std::array<const char*, 5> kAngleNames = {"bearing_deg", "elevation_deg", "roll_deg", "pitch_deg", "yaw_deg"};

QJsonValue orNull(const std::optional<double>& value) {
  return value && std::isfinite(*value) ? QJsonValue(*value) : QJsonValue(QJsonValue::Null);
}

QJsonObject statisticsJson(const ErrorStatistics& statistics) {
  QJsonObject object;
  object.insert(QStringLiteral("count"), static_cast<qint64>(statistics.count));
  object.insert(QStringLiteral("mean"), orNull(statistics.mean));
  object.insert(QStringLiteral("std"), orNull(statistics.std_dev));
  object.insert(QStringLiteral("max_abs"), orNull(statistics.max_abs));
  return object;
}

std::size_t stateIndex(TrackerState state) {
  const auto index = static_cast<std::size_t>(state) - 1;
  return std::min<std::size_t>(index, kStates.size() - 1);
}

}  // namespace

ErrorStatistics errorStatisticsOf(const std::vector<double>& errors) {
  ErrorStatistics statistics;
  statistics.count = errors.size();
  if (errors.empty()) return statistics;
  const double n = static_cast<double>(errors.size());
  const double mean = std::accumulate(errors.begin(), errors.end(), 0.0) / n;
  statistics.mean = mean;
  double max_abs = 0.0;
  double squares = 0.0;
  for (double e : errors) {
    max_abs = std::max(max_abs, std::abs(e));
    squares += (e - mean) * (e - mean);
  }
  statistics.max_abs = max_abs;
  if (errors.size() >= 2) statistics.std_dev = std::sqrt(squares / (n - 1.0));
  return statistics;
}

ManualRunSummary::ManualRunSummary(DockingEnvelopeSettings envelope)
    : envelope_(envelope), truth_dwell_(envelope), estimate_dwell_(envelope) {}

void ManualRunSummary::reset() { *this = ManualRunSummary(envelope_); }

void ManualRunSummary::closeInterval(std::int64_t timestamp_ns) {
  if (!previous_ns_) return;
  const std::int64_t step_ns = timestamp_ns - *previous_ns_;
  if (step_ns <= 0) return;  // a repeated or looping timestamp adds no time
  state_ns_[stateIndex(previous_state_)] += static_cast<double>(step_ns);
  last_period_ns_ = step_ns;
}

void ManualRunSummary::add(const FrameResult& result) {
  closeInterval(result.timestamp_ns);
  if (!first_ns_) first_ns_ = result.timestamp_ns;
  previous_ns_ = result.timestamp_ns;
  previous_state_ = result.state;
  ++frames_;

  const std::optional<Pose> estimate = result.bestPose();
  if (estimate) ++valid_poses_;
  estimate_dwell_.update(result.timestamp_ns, estimate);
  const GroundTruth* truth = result.frame && result.frame->truth ? &*result.frame->truth : nullptr;
  if (!truth) return;
  ++frames_with_truth_;
  truth_dwell_.update(result.timestamp_ns, truth->pose);
  if (!estimate || !estimate->isFinite() || !truth->pose.isFinite()) return;
  const double true_range = truth->pose.range_m();
  const double range_error = estimate->range_m() - true_range;
  range_error_m_.push_back(range_error);
  if (true_range > 0.0) range_error_pct_.push_back(100.0 * range_error / true_range);
  const std::array<double, 5> angle_error_rad = {
      wrapAngle(estimate->bearing_rad() - truth->pose.bearing_rad()),
      wrapAngle(estimate->elevation_rad() - truth->pose.elevation_rad()),
      wrapAngle(estimate->roll_rad - truth->pose.roll_rad),
      wrapAngle(estimate->pitch_rad - truth->pose.pitch_rad),
      wrapAngle(estimate->yaw_rad - truth->pose.yaw_rad)};
  for (std::size_t i = 0; i < angle_error_rad.size(); ++i) angle_error_deg_[i].push_back(radToDeg(angle_error_rad[i]));
}

std::optional<double> ManualRunSummary::duration_s() const {
  if (frames_ == 0) return std::nullopt;
  double total_ns = 0.0;
  for (double ns : state_ns_) total_ns += ns;
  return (total_ns + static_cast<double>(last_period_ns_)) * 1e-9;
}

double ManualRunSummary::timeInState_s(TrackerState state) const {
  double ns = state_ns_[stateIndex(state)];
  // The last frame lasts as long as the frame period before it.
  if (frames_ > 0 && previous_state_ == state) ns += static_cast<double>(last_period_ns_);
  return ns * 1e-9;
}

std::optional<double> ManualRunSummary::dockedAt_s() const {
  const auto at = truth_dwell_.dockedAt_ns();
  if (!at || !first_ns_) return std::nullopt;
  return static_cast<double>(*at - *first_ns_) * 1e-9;
}

QJsonObject ManualRunSummary::toJson() const {
  QJsonObject json;
  json.insert(QStringLiteral("format"), QStringLiteral("docksight-run-summary"));
  json.insert(QStringLiteral("version"), kRunSummaryFormatVersion);
  json.insert(QStringLiteral("frames"), static_cast<qint64>(frames_));
  json.insert(QStringLiteral("duration_s"), orNull(duration_s()));
  json.insert(QStringLiteral("first_timestamp_s"),
              orNull(first_ns_ ? std::optional<double>(static_cast<double>(*first_ns_) * 1e-9) : std::nullopt));

  QJsonObject states;
  for (TrackerState state : kStates)
    states.insert(QString::fromStdString(toString(state)), frames_ > 0 ? QJsonValue(timeInState_s(state)) : QJsonValue());
  json.insert(QStringLiteral("time_in_state_s"), states);

  QJsonObject pose_error;
  pose_error.insert(QStringLiteral("valid_poses"), static_cast<qint64>(valid_poses_));
  pose_error.insert(QStringLiteral("frames_with_truth"), static_cast<qint64>(frames_with_truth_));
  pose_error.insert(QStringLiteral("compared_poses"), static_cast<qint64>(range_error_m_.size()));
  pose_error.insert(QStringLiteral("range_error_m"), statisticsJson(rangeError_m()));
  pose_error.insert(QStringLiteral("range_error_pct"), statisticsJson(rangeError_pct()));
  QJsonObject angle_std;
  for (std::size_t i = 0; i < kAngleNames.size(); ++i)
    angle_std.insert(QLatin1String(kAngleNames[i]), orNull(errorStatisticsOf(angle_error_deg_[i]).std_dev));
  pose_error.insert(QStringLiteral("std_deg"), angle_std);
  json.insert(QStringLiteral("pose_error"), pose_error);

  QJsonObject envelope;
  envelope.insert(QStringLiteral("settings"),
                  parametersToJson(dockingEnvelopeParameterBinder().valuesOf(envelope_)));
  envelope.insert(QStringLiteral("inside_by_truth_s"),
                  frames_with_truth_ > 0 ? QJsonValue(truth_dwell_.insideTotal_s()) : QJsonValue());
  envelope.insert(QStringLiteral("inside_by_estimate_s"), frames_ > 0 ? QJsonValue(estimate_dwell_.insideTotal_s()) : QJsonValue());
  json.insert(QStringLiteral("envelope"), envelope);

  QJsonObject docked;
  docked.insert(QStringLiteral("by_truth"), frames_with_truth_ > 0 ? QJsonValue(truth_dwell_.docked()) : QJsonValue());
  docked.insert(QStringLiteral("at_s"), orNull(dockedAt_s()));
  docked.insert(QStringLiteral("by_estimate"), frames_ > 0 ? QJsonValue(estimate_dwell_.docked()) : QJsonValue());
  std::optional<double> estimate_at;
  if (const auto at = estimate_dwell_.dockedAt_ns(); at && first_ns_)
    estimate_at = static_cast<double>(*at - *first_ns_) * 1e-9;
  docked.insert(QStringLiteral("estimate_at_s"), orNull(estimate_at));
  json.insert(QStringLiteral("docked"), docked);
  return json;
}

Status ManualRunSummary::save(const std::string& directory) const {
  std::error_code error;
  if (directory.empty() || !std::filesystem::is_directory(directory, error))
    return Status::error("run summary: '" + directory + "' is not a directory");
  const std::string path = (std::filesystem::path(directory) / kRunSummaryFileName).string();
  return writeJsonAtomically(path, toJson());
}

}  // namespace docksight::core
