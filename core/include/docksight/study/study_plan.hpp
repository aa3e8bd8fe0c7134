#pragma once
// A docking study's plan (JSON, README "Docking studies"): which closed-loop runs to make. A
// grid takes every combination of the factors' listed values; a random plan draws `samples`
// combinations with its own seed (each factor a list to choose from or a {"min", "max"}
// range); either way every combination is run once per seed. Trials are numbered in a fixed
// order, so a trial's index, id and settings are the same wherever the plan is read.
#include <cstdint>
#include <string>
#include <vector>

#include <QJsonObject>
#include <QJsonValue>

#include "docksight/status.hpp"

namespace docksight::core {

// The factors a plan may vary, in the order they appear in trial settings and ids.
// start_range_m is the plan's range factor: it is not part of a trial's condition.
inline constexpr const char* kStudyFactors[] = {"scenario",       "start_range_m", "approach_speed_mps",
                                                "turbidity",      "depth_m",       "led_current_ma",
                                                "error_budget",   "distractors",   "identifier",
                                                "filter"};
inline constexpr const char* kStudyRangeFactor = "start_range_m";

struct StudyTrial final {
  int index = 0;                // position in the plan's trial list, from 0
  std::string id;               // "t0007-1a2b3c4d": index and a hash of settings and seed
  std::int64_t seed = 1;        // the simulator's noise seed and the error budget's world seed
  QJsonObject settings;         // factor name -> value, only the factors the plan names
  // The settings without the range factor: what trials are grouped by in the error model.
  QJsonObject condition() const;
  QJsonObject toJson() const;   // {"index", "id", "seed", "settings"}
};

struct StudyPlan final {
  std::string name;
  std::string description;
  std::string source_path;      // the file it was read from
  QJsonObject normalized;       // the plan as read, budget files made absolute: DIR/plan.json
  std::string hash;             // of `normalized`: summaries of another plan are refused
  int frame_limit = 0;          // frames per trial at most (0: the scenario's whole run)
  double range_bin_m = 2.0;     // width of the error statistics' range bins
  bool keep_frames = false;     // keep each trial's results.csv and truth.csv
  std::vector<std::string> factors;            // those the plan names, in kStudyFactors order
  std::vector<std::string> condition_factors;  // the same without the range factor
  std::vector<StudyTrial> trials;

  const StudyTrial* findTrial(const std::string& id_or_index) const;
};

// Reads and checks a plan file; every message names the file and the field.
Result<StudyPlan> loadStudyPlan(const std::string& path);
// The same from a JSON object; `context` (the file name) begins messages and relative budget
// files are taken from `directory`.
Result<StudyPlan> studyPlanFromJson(const QJsonObject& json, const std::string& context, const std::string& directory);

// "I/N" with 0 <= I < N: the shard that runs trials whose index % N == I.
struct StudyShard final {
  int index = 0;
  int count = 1;
  bool holds(int trial_index) const { return trial_index % count == index; }
};
Result<StudyShard> parseStudyShard(const std::string& text);

}  // namespace docksight::core
