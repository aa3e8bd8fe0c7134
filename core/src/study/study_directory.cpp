#include "docksight/study/study_directory.hpp"

#include <filesystem>

#include <QJsonDocument>

#include "docksight/io/json_file.hpp"

namespace docksight::core {

namespace fs = std::filesystem;

std::string studyPlanCopyPath(const std::string& directory) { return (fs::path(directory) / "plan.json").string(); }

std::string trialDirectory(const std::string& directory, const StudyTrial& trial) {
  return (fs::path(directory) / "trials" / trial.id).string();
}

std::string trialSummaryPath(const std::string& directory, const StudyTrial& trial) {
  return (fs::path(trialDirectory(directory, trial)) / "summary.json").string();
}

bool trialDone(const std::string& directory, const StudyTrial& trial) {
  std::error_code error;
  return fs::is_regular_file(trialSummaryPath(directory, trial), error);
}

Result<StudyPlan> studyPlanOfDirectory(const std::string& directory) {
  const std::string path = studyPlanCopyPath(directory);
  std::error_code error;
  if (!fs::exists(path, error))
    return Status::error(directory + ": not a study directory (no plan.json; run study --plan first)");
  auto json = readJsonObject(path);
  if (!json) return json.status();
  // Budget files in the copy are absolute already: the directory does not matter.
  return studyPlanFromJson(json.value(), path, directory);
}

Status prepareStudyDirectory(const std::string& directory, const StudyPlan& plan) {
  std::error_code error;
  fs::create_directories(fs::path(directory) / "trials", error);
  if (error) return Status::error(directory + ": cannot create the study directory: " + error.message());
  const std::string path = studyPlanCopyPath(directory);
  if (fs::exists(path, error)) {
    auto existing = studyPlanOfDirectory(directory);
    if (!existing) return existing.status();
    if (existing->hash != plan.hash)
      return Status::error(directory + " holds the study of another plan ('" + existing->name + "', hash " +
                           existing->hash + "), not of " + plan.source_path + " ('" + plan.name + "', hash " +
                           plan.hash + "): choose another --out");
    return Status::ok();
  }
  // Shards starting together may all write it: each writes the same bytes, and the rename
  // makes every reader see one whole file.
  return writeFileAtomically(path, QJsonDocument(plan.normalized).toJson(QJsonDocument::Indented).toStdString());
}

}  // namespace docksight::core
