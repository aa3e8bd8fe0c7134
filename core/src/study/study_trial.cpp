#include "docksight/study/study_trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include <QJsonValue>

#include "docksight/config.hpp"
#include "docksight/io/json_file.hpp"
#include "docksight/io/results_csv.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/pose/pose_error_statistics.hpp"
#include "docksight/study/study_directory.hpp"
#include "docksight/study/trial_error_cells.hpp"

namespace docksight::core {

namespace {

// Nearest-rank percentile of sorted values (0 for none).
double percentileOf(const std::vector<double>& sorted, double fraction) {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

QJsonValue optionalNumber(const std::optional<double>& value) {
  return value ? QJsonValue(*value) : QJsonValue(QJsonValue::Null);
}

// What the trial's frames said about acquisition and dropouts.
struct TrackingRecord {
  std::size_t frames = 0;
  std::size_t valid_poses = 0;
  std::optional<std::int64_t> first_frame_ns;
  std::optional<double> first_pose_range_m;  // true range at the first valid 6-DOF pose
  std::optional<double> first_pose_time_s;
  std::optional<double> tracking_time_s;     // first frame in Tracking
  std::size_t frames_since_first_pose = 0;
  std::size_t valid_since_first_pose = 0;
  int lost_episodes = 0;
  std::optional<TrackerState> previous_state;

  void add(const FrameResult& result, const Pose& truth, bool valid_pose) {
    ++frames;
    if (!first_frame_ns) first_frame_ns = result.timestamp_ns;
    const double t_s = static_cast<double>(result.timestamp_ns - *first_frame_ns) * 1e-9;
    if (valid_pose) ++valid_poses;
    if (valid_pose && !first_pose_range_m) {
      first_pose_range_m = truth.range_m();
      first_pose_time_s = t_s;
    }
    if (first_pose_range_m) {
      ++frames_since_first_pose;
      valid_since_first_pose += valid_pose;
    }
    if (result.state == TrackerState::Tracking && !tracking_time_s) tracking_time_s = t_s;
    if (result.state == TrackerState::Lost && previous_state != TrackerState::Lost) ++lost_episodes;
    previous_state = result.state;
  }

  QJsonObject toJson() const {
    return QJsonObject{
        {"frames", static_cast<qint64>(frames)},
        {"valid_poses", static_cast<qint64>(valid_poses)},
        {"first_pose_range_m", optionalNumber(first_pose_range_m)},
        {"first_pose_time_s", optionalNumber(first_pose_time_s)},
        {"time_to_tracking_s", optionalNumber(tracking_time_s)},
        {"coverage_after_first_pose",
         frames_since_first_pose ? QJsonValue(static_cast<double>(valid_since_first_pose) /
                                              static_cast<double>(frames_since_first_pose))
                                 : QJsonValue(QJsonValue::Null)},
        {"lost_episodes", lost_episodes}};
  }
};

// The keep-frames outputs of a trial.
struct FrameFiles {
  std::unique_ptr<ResultsCsvWriter> results;
  std::unique_ptr<TruthCsvWriter> truth;
};

}  // namespace

Result<Configuration> studyTrialConfiguration(const StudyTrial& trial) {
  // The default configuration's source is the simulator: its parameters take the settings.
  PipelineOverrides overrides;
  overrides.outputs = std::vector<std::string>{};  // a study sends no datagrams
  if (trial.settings.contains("identifier")) overrides.identifier = trial.settings.value("identifier").toString().toStdString();
  if (trial.settings.contains("filter")) overrides.filter = trial.settings.value("filter").toString().toStdString();
  auto configuration = resolveConfiguration(overrides);
  if (!configuration) return configuration.status();
  QJsonObject& simulator = configuration->parameters[configuration->source];
  simulator.insert("seed", static_cast<qint64>(trial.seed));
  simulator.insert("world_seed", static_cast<qint64>(trial.seed));
  simulator.insert("real_time", false);
  simulator.insert("loop", false);
  for (const char* name : {"scenario", "start_range_m", "approach_speed_mps", "turbidity", "depth_m", "led_current_ma",
                           "error_budget", "distractors", "stray_lights"})
    if (trial.settings.contains(QLatin1String(name))) simulator.insert(QLatin1String(name), trial.settings.value(QLatin1String(name)));
  return configuration;
}

Result<QJsonObject> runStudyTrial(PluginRegistry& registry, const StudyPlan& plan, const StudyTrial& trial,
                                  const std::string& frames_directory) {
  const std::string context = "trial " + trial.id;
  auto configuration = studyTrialConfiguration(trial);
  if (!configuration) return Status::error(context + ": " + configuration.error());
  auto created = Pipeline::create(registry, configuration.value());
  if (!created) return Status::error(context + ": " + created.error());
  Pipeline& pipeline = *created.value();
  if (!pipeline.sourceCapabilities().ground_truth)
    return Status::error(context + ": the configuration's source '" + pipeline.sourceId() + "' gives no ground truth");
  FrameFiles files;
  if (!frames_directory.empty()) {
    auto results = ResultsCsvWriter::create(frames_directory + "/results.csv", pipeline.uuv());
    if (!results) return Status::error(context + ": " + results.error());
    files.results = std::move(results).value();
    auto truth = TruthCsvWriter::create(frames_directory + "/truth.csv", pipeline.uuv());
    if (!truth) return Status::error(context + ": " + truth.error());
    files.truth = std::move(truth).value();
  }
  if (auto s = pipeline.start(); !s) return Status::error(context + ": " + s.message());

  PoseErrorOptions error_options;
  error_options.range_bin_m = plan.range_bin_m;
  PoseErrorStatistics statistics(error_options);
  TrialErrorCells cells(plan.range_bin_m);
  TrackingRecord tracking;
  std::vector<double> latency_us;
  const auto started = std::chrono::steady_clock::now();
  while (plan.frame_limit == 0 || tracking.frames < static_cast<std::size_t>(plan.frame_limit)) {
    auto result = pipeline.step();
    if (!result) {
      if (result.status().code() == StatusCode::EndOfStream) break;
      pipeline.stop();
      return Status::error(context + ": " + result.error());
    }
    if (!result->frame) continue;  // the simulator always delivers; nothing to score without one
    if (!result->frame_problem.empty()) {
      pipeline.stop();
      return Status::error(context + ": frame " + std::to_string(result->sequence) + ": " + result->frame_problem);
    }
    if (!result->frame->truth) {
      pipeline.stop();
      return Status::error(context + ": frame " + std::to_string(result->sequence) + " has no ground truth");
    }
    const Pose& truth = result->frame->truth->pose;
    const std::size_t scored_before = statistics.samples().size();
    statistics.add(truth, result->measurement.value_or(PoseSolution{}));
    const bool valid_pose = statistics.samples().size() > scored_before;
    if (valid_pose) cells.add(statistics.samples().back());
    tracking.add(result.value(), truth, valid_pose);
    double frame_us = 0.0;
    for (const StageTiming& timing : result->timings) frame_us += timing.duration_us;
    latency_us.push_back(frame_us);
    if (files.results) {
      if (auto s = files.results->write(result.value()); !s) return Status::error(context + ": " + s.message());
      if (auto s = files.truth->write(result->sequence, *result->frame->truth); !s)
        return Status::error(context + ": " + s.message());
    }
  }
  pipeline.stop();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (files.results) {
    if (auto s = files.results->finish(); !s) return Status::error(context + ": " + s.message());
    if (auto s = files.truth->finish(); !s) return Status::error(context + ": " + s.message());
  }
  if (tracking.frames == 0) return Status::error(context + ": the simulator delivered no frame");

  QJsonObject result = tracking.toJson();
  result.insert("range_bin_m", plan.range_bin_m);
  result.insert("cells", cells.toJson());
  std::sort(latency_us.begin(), latency_us.end());
  const QJsonObject latency{{"p50_us", percentileOf(latency_us, 0.50)},
                            {"p95_us", percentileOf(latency_us, 0.95)},
                            {"p99_us", percentileOf(latency_us, 0.99)},
                            {"frames", static_cast<qint64>(latency_us.size())},
                            {"wall_s", wall_s}};
  return QJsonObject{{"format", kStudyTrialFormat},
                     {"plan", QString::fromStdString(plan.name)},
                     {"plan_hash", QString::fromStdString(plan.hash)},
                     {"trial", trial.toJson()},
                     {"result", result},
                     {"latency", latency}};
}

Status runStudyTrialInto(PluginRegistry& registry, const StudyPlan& plan, const StudyTrial& trial,
                         const std::string& directory, bool keep_frames) {
  const std::string trial_directory = trialDirectory(directory, trial);
  std::error_code error;
  std::filesystem::create_directories(trial_directory, error);
  if (error) return Status::error(trial_directory + ": cannot create the trial directory: " + error.message());
  auto summary = runStudyTrial(registry, plan, trial, keep_frames || plan.keep_frames ? trial_directory : std::string());
  if (!summary) return summary.status();
  return writeJsonAtomically(trialSummaryPath(directory, trial), summary.value());
}

}  // namespace docksight::core
