#pragma once
// A study's output directory:
//   DIR/plan.json                 the plan (budget files made absolute); names the study
//   DIR/trials/<id>/summary.json  one per finished trial, written whole or not at all
//   DIR/trials/<id>/results.csv, truth.csv   with --keep-frames
//   DIR/error_model.csv, error_model.json, coverage.csv, plots/*.png   from --merge
// A trial is done when its summary.json exists; anything else in its directory (a killed
// run's temporary file) is ignored, and the trial is run again from scratch.
#include <string>

#include "docksight/status.hpp"
#include "docksight/study/study_plan.hpp"

namespace docksight::core {

std::string studyPlanCopyPath(const std::string& directory);
std::string trialDirectory(const std::string& directory, const StudyTrial& trial);
std::string trialSummaryPath(const std::string& directory, const StudyTrial& trial);
bool trialDone(const std::string& directory, const StudyTrial& trial);

// Creates DIR (and DIR/trials) and writes DIR/plan.json, or checks that the one there is this
// plan's: a directory holding another plan's study is refused, naming both.
Status prepareStudyDirectory(const std::string& directory, const StudyPlan& plan);
// The plan a study directory holds (its plan.json).
Result<StudyPlan> studyPlanOfDirectory(const std::string& directory);

}  // namespace docksight::core
