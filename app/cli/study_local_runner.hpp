#pragma once
// The local runner: the plan's unfinished trials, each in a worker process of its own
// (`docksight-cli study --plan P --out DIR --trial ID`), at most `workers` at once. A worker
// that crashes loses its trial only; the trial has no summary and is run again next time.
#include <string>

#include "docksight/study/study_plan.hpp"

namespace docksight::cli {

struct LocalRunRequest final {
  std::string plan_path;      // as given: the workers read the same file
  std::string out_directory;
  int workers = 1;
  bool keep_frames = false;
};

// 0 when every trial has a summary at the end, 1 when some failed (each reported on stderr).
int runStudyLocally(const core::StudyPlan& plan, const LocalRunRequest& request);

}  // namespace docksight::cli
