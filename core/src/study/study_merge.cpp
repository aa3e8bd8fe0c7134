#include "docksight/study/study_merge.hpp"

#include <filesystem>
#include <set>

#include <QJsonArray>

#include "docksight/io/json_file.hpp"
#include "docksight/study/study_directory.hpp"
#include "docksight/study/study_plots.hpp"
#include "docksight/study/study_trial.hpp"

namespace docksight::core {

namespace fs = std::filesystem;

namespace {

std::optional<double> optionalNumber(const QJsonObject& json, const char* key) {
  const QJsonValue v = json.value(QLatin1String(key));
  if (v.isDouble()) return v.toDouble();
  return std::nullopt;
}

Result<TrialRecord> recordOf(const QJsonObject& summary, const StudyTrial& trial, const StudyPlan& plan,
                             const std::string& path) {
  TrialRecord record;
  record.trial = &trial;
  const QJsonObject result = summary.value("result").toObject();
  const QJsonValue cells = result.value("cells");
  if (!cells.isArray()) return Status::error(path + ": 'result.cells' is missing");
  auto parsed = TrialErrorCells::fromJson(cells.toArray(), plan.range_bin_m, path + ": result.cells");
  if (!parsed) return parsed.status();
  record.cells = std::move(parsed).value();
  record.frames = static_cast<std::size_t>(result.value("frames").toDouble(0));
  record.first_pose_range_m = optionalNumber(result, "first_pose_range_m");
  record.time_to_tracking_s = optionalNumber(result, "time_to_tracking_s");
  record.coverage_after_first_pose = optionalNumber(result, "coverage_after_first_pose");
  record.lost_episodes = result.value("lost_episodes").toInt(0);
  return record;
}

}  // namespace

Result<std::vector<TrialRecord>> readTrialSummaries(const std::string& directory, const StudyPlan& plan,
                                                    std::vector<std::string>& missing) {
  std::vector<TrialRecord> records;
  std::vector<std::string> foreign;  // summaries of another plan
  std::set<std::string> known;
  for (const StudyTrial& trial : plan.trials) {
    known.insert(trial.id);
    const std::string path = trialSummaryPath(directory, trial);
    if (!trialDone(directory, trial)) {
      missing.push_back(trial.id);
      continue;
    }
    auto summary = readJsonObject(path);
    if (!summary) return summary.status();
    if (summary->value("format").toString() != QLatin1String(kStudyTrialFormat))
      return Status::error(path + ": not a trial summary of this DockSight ('format' is not " +
                           std::string(kStudyTrialFormat) + ")");
    const std::string hash = summary->value("plan_hash").toString().toStdString();
    if (hash != plan.hash) {
      foreign.push_back(path + " (plan '" + summary->value("plan").toString().toStdString() + "', hash " + hash + ")");
      continue;
    }
    if (summary->value("trial").toObject().value("settings").toObject() != trial.settings)
      return Status::error(path + ": its settings are not those of trial " + trial.id + " in " + studyPlanCopyPath(directory));
    auto record = recordOf(summary.value(), trial, plan, path);
    if (!record) return record.status();
    records.push_back(std::move(record).value());
  }
  // A trial directory the plan does not name is another plan's too.
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(fs::path(directory) / "trials", error)) {
    const std::string name = entry.path().filename().string();
    if (!known.count(name) && fs::exists(entry.path() / "summary.json"))
      foreign.push_back((entry.path() / "summary.json").string() + " (a trial plan.json does not have)");
  }
  if (!foreign.empty()) {
    std::string text = directory + " holds summaries of another plan than its plan.json ('" + plan.name + "', hash " +
                       plan.hash + "): ";
    for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) text += (i ? "; " : "") + foreign[i];
    if (foreign.size() > 5) text += "; and " + std::to_string(foreign.size() - 5) + " more";
    return Status::error(text);
  }
  return records;
}

Result<StudyMergeOutcome> mergeStudyDirectory(const std::string& directory) {
  auto plan = studyPlanOfDirectory(directory);
  if (!plan) return plan.status();
  std::vector<std::string> missing;
  auto records = readTrialSummaries(directory, plan.value(), missing);
  if (!records) return records.status();
  if (records->empty()) return Status::error(directory + ": no trial has a summary yet; nothing to merge");
  ErrorModel model = buildErrorModel(plan.value(), records.value());
  model.trials_missing = missing;
  StudyMergeOutcome outcome;
  outcome.trials_merged = model.trials_merged;
  outcome.cells = model.cells.size();
  if (!missing.empty())
    outcome.warnings.push_back(std::to_string(missing.size()) + " of " + std::to_string(plan->trials.size()) +
                               " trials have no summary and are left out (first: " + missing.front() + ")");
  const fs::path dir(directory);
  if (auto s = writeFileAtomically((dir / "error_model.csv").string(), model.toCsv()); !s) return s;
  if (auto s = writeJsonAtomically((dir / "error_model.json").string(), model.toJson()); !s) return s;
  if (auto s = writeFileAtomically((dir / "coverage.csv").string(), model.coverageCsv()); !s) return s;
  auto plots = writeErrorModelPlots(model, (dir / "plots").string());
  if (!plots) return plots.status();
  outcome.written = (dir / "error_model.csv").string() + ", error_model.json, coverage.csv, " +
                    std::to_string(plots.value()) + " plots in plots/";
  return outcome;
}

}  // namespace docksight::core
