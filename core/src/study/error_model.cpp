#include "docksight/study/error_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>

#include "docksight/pose/pose_consistency.hpp"
#include "docksight/study/study_statistics.hpp"

namespace docksight::core {

namespace {

constexpr double kConfidence = 0.95;

std::string numberText(double value) {
  // Shortest text that reads back as the same double.
  return QString::number(value, 'g', QLocale::FloatingPointShortest).toStdString();
}

std::string optionalText(const std::optional<double>& value) { return value ? numberText(*value) : std::string(); }

// A condition value as a CSV field (text values never hold commas: ids, names and paths).
std::string fieldText(const QJsonValue& value) {
  if (value.isString()) return value.toString().toStdString();
  if (value.isDouble()) return numberText(value.toDouble());
  return std::string();
}

QJsonValue intervalJson(const std::optional<std::pair<double, double>>& ci) {
  if (!ci) return QJsonValue(QJsonValue::Null);
  return QJsonArray{ci->first, ci->second};
}

QJsonObject spreadJson(const FigureSpread& spread) {
  if (spread.trials == 0) return QJsonObject{{"trials", 0}};
  return QJsonObject{{"trials", static_cast<qint64>(spread.trials)},
                     {"mean", spread.mean},
                     {"min", spread.min},
                     {"max", spread.max}};
}

}  // namespace

void FigureSpread::add(double value) {
  min = trials ? std::min(min, value) : value;
  max = trials ? std::max(max, value) : value;
  mean += (value - mean) / static_cast<double>(++trials);
}

std::array<QuantityEstimate, kStudyQuantities> estimateCell(const std::vector<ErrorSums>& per_trial) {
  std::array<QuantityEstimate, kStudyQuantities> estimates{};
  ErrorSums pooled;
  for (const ErrorSums& sums : per_trial) pooled.merge(sums);
  const double n_total = static_cast<double>(pooled.count);
  const double k = static_cast<double>(per_trial.size());
  double sum_n_sq = 0.0;
  for (const ErrorSums& sums : per_trial) sum_n_sq += static_cast<double>(sums.count) * static_cast<double>(sums.count);
  for (std::size_t q = 0; q < kStudyQuantities; ++q) {
    QuantityEstimate& e = estimates[q];
    e.bias = pooled.mean(q);
    e.std_dev = std::sqrt(pooled.variance(q));
    e.effective_count = n_total;
    if (per_trial.size() < 2) continue;
    // Bias: the trials' means are the independent samples.
    double mean_of_means = 0.0;
    for (const ErrorSums& sums : per_trial) mean_of_means += sums.mean(q) / k;
    double spread = 0.0;
    for (const ErrorSums& sums : per_trial) spread += (sums.mean(q) - mean_of_means) * (sums.mean(q) - mean_of_means);
    const double s_means = std::sqrt(spread / (k - 1.0));
    const double half = studentTQuantile(0.5 + kConfidence / 2.0, k - 1.0) * s_means / std::sqrt(k);
    e.bias_ci = std::pair{e.bias - half, e.bias + half};
    // Std: one-way ANOVA intraclass correlation -> design effect -> effective count.
    double between = 0.0, within = 0.0;
    for (const ErrorSums& sums : per_trial) {
      const double d = sums.mean(q) - e.bias;
      between += static_cast<double>(sums.count) * d * d;
      within += static_cast<double>(sums.count > 0 ? sums.count - 1 : 0) * sums.variance(q);
    }
    const double ms_between = between / (k - 1.0);
    double rho = 1.0;  // no frame-to-frame spread within trials to compare with: assume the worst
    if (n_total - k >= 1.0) {
      const double ms_within = within / (n_total - k);
      const double n0 = (n_total - sum_n_sq / n_total) / (k - 1.0);
      const double denominator = ms_between + (n0 - 1.0) * ms_within;
      rho = denominator > 0.0 ? std::clamp((ms_between - ms_within) / denominator, 0.0, 1.0) : 0.0;
    }
    const double n_bar = n_total / k;
    e.effective_count = n_total / (1.0 + (n_bar - 1.0) * rho);
    const double dof = std::max(1.0, e.effective_count - 1.0);
    const double alpha = 1.0 - kConfidence;
    e.std_ci = std::pair{e.std_dev * std::sqrt(dof / chiSquareQuantile(1.0 - alpha / 2.0, dof)),
                         e.std_dev * std::sqrt(dof / chiSquareQuantile(alpha / 2.0, dof))};
  }
  return estimates;
}

ErrorModel buildErrorModel(const StudyPlan& plan, const std::vector<TrialRecord>& trials) {
  ErrorModel model;
  model.plan = plan.name;
  model.plan_hash = plan.hash;
  model.range_bin_m = plan.range_bin_m;
  model.condition_factors = plan.condition_factors;
  std::map<std::string, std::size_t> condition_index;
  // condition -> cell key -> each trial's sums
  std::map<std::size_t, std::map<ErrorCellKey, std::vector<ErrorSums>>> grouped;
  std::vector<const TrialRecord*> ordered;
  for (const TrialRecord& record : trials) ordered.push_back(&record);
  std::sort(ordered.begin(), ordered.end(),
            [](const TrialRecord* a, const TrialRecord* b) { return a->trial->index < b->trial->index; });
  for (const TrialRecord* record : ordered) {
    const QJsonObject settings = record->trial->condition();
    const std::string key = QJsonDocument(settings).toJson(QJsonDocument::Compact).toStdString();
    auto [it, added] = condition_index.emplace(key, model.conditions.size());
    if (added) model.conditions.push_back(ErrorModelCondition{settings, 0, {}, {}, {}, {}});
    ErrorModelCondition& condition = model.conditions[it->second];
    ++condition.trial_count;
    if (record->first_pose_range_m) condition.first_pose_range_m.add(*record->first_pose_range_m);
    if (record->time_to_tracking_s) condition.time_to_tracking_s.add(*record->time_to_tracking_s);
    if (record->coverage_after_first_pose) condition.coverage_after_first_pose.add(*record->coverage_after_first_pose);
    condition.lost_episodes.add(record->lost_episodes);
    for (const auto& [cell_key, sums] : record->cells.cells()) grouped[it->second][cell_key].push_back(sums);
    ++model.trials_merged;
  }
  for (const auto& [condition, cells] : grouped) {
    for (const auto& [key, per_trial] : cells) {
      ErrorModelCell cell;
      cell.condition = condition;
      cell.range_bin_low_m = key.range_bin * plan.range_bin_m;
      cell.range_bin_high_m = (key.range_bin + 1) * plan.range_bin_m;
      cell.led_count = key.led_count;
      cell.trial_count = per_trial.size();
      for (const ErrorSums& sums : per_trial) cell.pooled.merge(sums);
      cell.quantities = estimateCell(per_trial);
      model.cells.push_back(cell);
    }
  }
  return model;
}

std::string ErrorModel::toCsv() const {
  std::string csv;
  for (const std::string& factor : condition_factors) csv += factor + ",";
  csv += "range_bin_low_m,range_bin_high_m,led_count,trial_count,frame_count";
  for (const char* q : kStudyQuantityNames)
    for (const char* column : {"_bias", "_bias_ci_low", "_bias_ci_high", "_std", "_std_ci_low", "_std_ci_high",
                               "_effective_count"})
      csv += std::string(",") + q + column;
  csv += "\n";
  for (const ErrorModelCell& cell : cells) {
    const QJsonObject& settings = conditions[cell.condition].settings;
    for (const std::string& factor : condition_factors) csv += fieldText(settings.value(QString::fromStdString(factor))) + ",";
    csv += numberText(cell.range_bin_low_m) + "," + numberText(cell.range_bin_high_m) + "," +
           std::to_string(cell.led_count) + "," + std::to_string(cell.trial_count) + "," +
           std::to_string(cell.pooled.count);
    for (const QuantityEstimate& e : cell.quantities) {
      const auto low = [](const auto& ci) { return ci ? std::optional<double>(ci->first) : std::nullopt; };
      const auto high = [](const auto& ci) { return ci ? std::optional<double>(ci->second) : std::nullopt; };
      csv += "," + numberText(e.bias) + "," + optionalText(low(e.bias_ci)) + "," + optionalText(high(e.bias_ci)) + "," +
             numberText(e.std_dev) + "," + optionalText(low(e.std_ci)) + "," + optionalText(high(e.std_ci)) + "," +
             numberText(e.effective_count);
    }
    csv += "\n";
  }
  return csv;
}

std::string ErrorModel::coverageCsv() const {
  std::string csv;
  for (const std::string& factor : condition_factors) csv += factor + ",";
  csv += "trial_count";
  const char* figures[] = {"first_pose_range_m", "time_to_tracking_s", "coverage_after_first_pose", "lost_episodes"};
  for (const char* figure : figures)
    for (const char* column : {"_trials", "_mean", "_min", "_max"}) csv += std::string(",") + figure + column;
  csv += "\n";
  for (const ErrorModelCondition& condition : conditions) {
    for (const std::string& factor : condition_factors)
      csv += fieldText(condition.settings.value(QString::fromStdString(factor))) + ",";
    csv += std::to_string(condition.trial_count);
    for (const FigureSpread* spread : {&condition.first_pose_range_m, &condition.time_to_tracking_s,
                                       &condition.coverage_after_first_pose, &condition.lost_episodes}) {
      csv += "," + std::to_string(spread->trials);
      if (spread->trials == 0) csv += ",,,";
      else csv += "," + numberText(spread->mean) + "," + numberText(spread->min) + "," + numberText(spread->max);
    }
    csv += "\n";
  }
  return csv;
}

QJsonObject ErrorModel::toJson() const {
  QJsonArray factor_names, quantity_names, condition_array, cell_array, missing;
  for (const std::string& factor : condition_factors) factor_names.append(QString::fromStdString(factor));
  for (const char* q : kStudyQuantityNames) quantity_names.append(QLatin1String(q));
  for (const std::string& id : trials_missing) missing.append(QString::fromStdString(id));
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const ErrorModelCondition& c = conditions[i];
    char plot[64];
    std::snprintf(plot, sizeof plot, "plots/condition-%02zu.png", i);
    condition_array.append(QJsonObject{{"index", static_cast<qint64>(i)},
                                       {"settings", c.settings},
                                       {"trial_count", static_cast<qint64>(c.trial_count)},
                                       {"plot", QLatin1String(plot)},
                                       {"first_pose_range_m", spreadJson(c.first_pose_range_m)},
                                       {"time_to_tracking_s", spreadJson(c.time_to_tracking_s)},
                                       {"coverage_after_first_pose", spreadJson(c.coverage_after_first_pose)},
                                       {"lost_episodes", spreadJson(c.lost_episodes)}});
  }
  for (const ErrorModelCell& cell : cells) {
    QJsonObject errors;
    for (std::size_t q = 0; q < kStudyQuantities; ++q) {
      const QuantityEstimate& e = cell.quantities[q];
      errors.insert(QLatin1String(kStudyQuantityNames[q]),
                    QJsonObject{{"bias", e.bias},
                                {"bias_ci", intervalJson(e.bias_ci)},
                                {"std", e.std_dev},
                                {"std_ci", intervalJson(e.std_ci)},
                                {"effective_count", e.effective_count}});
    }
    cell_array.append(QJsonObject{{"condition", static_cast<qint64>(cell.condition)},
                                  {"range_bin_low_m", cell.range_bin_low_m},
                                  {"range_bin_high_m", cell.range_bin_high_m},
                                  {"led_count", cell.led_count},
                                  {"trial_count", static_cast<qint64>(cell.trial_count)},
                                  {"frame_count", static_cast<qint64>(cell.pooled.count)},
                                  {"errors", errors}});
  }
  return QJsonObject{{"format", kErrorModelFormat},
                     {"plan", QString::fromStdString(plan)},
                     {"plan_hash", QString::fromStdString(plan_hash)},
                     {"range_bin_m", range_bin_m},
                     {"confidence", kConfidence},
                     {"quantities", quantity_names},
                     {"condition_factors", factor_names},
                     {"trials_merged", static_cast<qint64>(trials_merged)},
                     {"trials_missing", missing},
                     {"conditions", condition_array},
                     {"cells", cell_array}};
}

}  // namespace docksight::core
