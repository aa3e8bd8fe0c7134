#pragma once
// The tracker's error model from a study's trials: per condition (the plan's factors other
// than the seed and the start range) x true-range bin x LED count, the bias and standard
// deviation of every error quantity with 95 % confidence intervals, and per condition the
// acquisition and dropout figures. Formats in README "Docking studies" (error_model.csv,
// error_model.json, coverage.csv).
//
// Frames within one trial are correlated (one true world, one approach, a tracker that
// remembers), so the intervals do not treat every frame as independent:
//   - bias: the pooled frame mean; its interval is bias +- t(0.975, m-1) s_m / sqrt(m) with s_m
//     the standard deviation of the m trials' own means (trials are the independent units);
//   - std: the pooled frame standard deviation; its interval is the chi-square one on an
//     effective count n_eff = N / (1 + (n_bar - 1) rho), rho the intraclass correlation of the
//     errors within trials (one-way ANOVA estimate, clipped to [0, 1]).
// A cell with fewer than two trials has no intervals (null / empty).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <QJsonObject>

#include "docksight/study/study_plan.hpp"
#include "docksight/study/trial_error_cells.hpp"

namespace docksight::core {

inline constexpr const char* kErrorModelFormat = "docksight-error-model/1";

// What the merge reads from one trial's summary.
struct TrialRecord final {
  const StudyTrial* trial = nullptr;
  TrialErrorCells cells{1.0};
  std::size_t frames = 0;
  std::optional<double> first_pose_range_m;
  std::optional<double> time_to_tracking_s;
  std::optional<double> coverage_after_first_pose;
  int lost_episodes = 0;
};

struct QuantityEstimate final {
  double bias = 0.0;
  double std_dev = 0.0;
  std::optional<std::pair<double, double>> bias_ci;
  std::optional<std::pair<double, double>> std_ci;
  double effective_count = 0.0;
};

struct ErrorModelCell final {
  std::size_t condition = 0;  // index into ErrorModel::conditions
  double range_bin_low_m = 0.0;
  double range_bin_high_m = 0.0;
  int led_count = 3;
  std::size_t trial_count = 0;  // trials with at least one valid pose in the cell
  ErrorSums pooled;
  std::array<QuantityEstimate, kStudyQuantities> quantities;
};

// Mean, min and max over the trials where the figure exists.
struct FigureSpread final {
  std::size_t trials = 0;
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
  void add(double value);
};

struct ErrorModelCondition final {
  QJsonObject settings;  // the condition factors' values
  std::size_t trial_count = 0;
  FigureSpread first_pose_range_m;
  FigureSpread time_to_tracking_s;
  FigureSpread coverage_after_first_pose;
  FigureSpread lost_episodes;
};

struct ErrorModel final {
  std::string plan;
  std::string plan_hash;
  double range_bin_m = 2.0;
  std::vector<std::string> condition_factors;
  std::vector<ErrorModelCondition> conditions;  // in the order of their first trial
  std::vector<ErrorModelCell> cells;            // by condition, range bin, LED count
  std::size_t trials_merged = 0;
  std::vector<std::string> trials_missing;      // ids of the plan's trials without a summary

  std::string toCsv() const;          // error_model.csv
  std::string coverageCsv() const;    // coverage.csv
  QJsonObject toJson() const;         // error_model.json
};

// The estimates of one cell from its trials' sums (each trial's ErrorSums for that cell).
std::array<QuantityEstimate, kStudyQuantities> estimateCell(const std::vector<ErrorSums>& per_trial);

ErrorModel buildErrorModel(const StudyPlan& plan, const std::vector<TrialRecord>& trials);

}  // namespace docksight::core
