#pragma once
// One trial of a study: a closed-loop run of the simulator through the pipeline built from the
// default configuration (resources/config/default.json) with the trial's settings over it,
// scored frame by frame against the simulator's truth, in this process.
//
// Its summary (DIR/trials/<id>/summary.json, README "Docking studies"):
//   {"format": "docksight-study-trial/1", "plan": NAME, "plan_hash": ..., "trial": {index, id,
//    seed, settings}, "result": {...}, "latency": {...}}
// Everything under "result" is a pure function of the plan and the trial: the same numbers,
// bit for bit, whichever process, shard or host ran it. "latency" holds the timing figures,
// which a comparison of two runs ignores.
#include <string>

#include <QJsonObject>

#include "docksight/config.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/status.hpp"
#include "docksight/study/study_plan.hpp"

namespace docksight::core {

inline constexpr const char* kStudyTrialFormat = "docksight-study-trial/1";

// The pipeline configuration a trial runs: the default one, the trial's identifier and filter,
// no pose outputs, and the trial's settings and seed as simulator parameters.
Result<Configuration> studyTrialConfiguration(const StudyTrial& trial);

// Runs the trial and returns its summary (not yet written). With `frames_directory` set,
// results.csv and truth.csv of every frame are written there.
Result<QJsonObject> runStudyTrial(PluginRegistry& registry, const StudyPlan& plan, const StudyTrial& trial,
                                  const std::string& frames_directory = {});

// Runs the trial and writes DIR/trials/<id>/summary.json (through a temporary file renamed
// over it, so a killed run never leaves one); frames too when the plan or `keep_frames` asks.
Status runStudyTrialInto(PluginRegistry& registry, const StudyPlan& plan, const StudyTrial& trial,
                         const std::string& directory, bool keep_frames);

}  // namespace docksight::core
