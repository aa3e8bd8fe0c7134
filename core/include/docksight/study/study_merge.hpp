#pragma once
// study --merge DIR: every trial summary of a study directory into the error model
// (error_model.csv, error_model.json), coverage.csv and plots/condition-NN.png. Summaries of
// another plan than DIR/plan.json's are refused, naming them; trials without a summary are
// left out and named in a warning (and in error_model.json's trials_missing).
#include <string>
#include <vector>

#include "docksight/status.hpp"
#include "docksight/study/error_model.hpp"
#include "docksight/study/study_plan.hpp"

namespace docksight::core {

// Reads DIR/trials/*/summary.json of `plan`'s study; `missing` gets the ids without one.
Result<std::vector<TrialRecord>> readTrialSummaries(const std::string& directory, const StudyPlan& plan,
                                                    std::vector<std::string>& missing);

struct StudyMergeOutcome final {
  std::size_t trials_merged = 0;
  std::size_t cells = 0;
  std::vector<std::string> warnings;
  std::string written;  // the files, for the operator
};

Result<StudyMergeOutcome> mergeStudyDirectory(const std::string& directory);

}  // namespace docksight::core
