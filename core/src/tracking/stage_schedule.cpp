#include "docksight/tracking/stage_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <QJsonArray>
#include <QJsonValue>

namespace docksight::core {

namespace {

// The schedule's variable mapped so that it increases along the approach: separation grows as
// the UUV closes, range shrinks.
double progress(ScheduleVariable by, double value) {
  return by == ScheduleVariable::RangeM ? -value : value;
}

std::string describe(double value) {
  std::ostringstream stream;
  stream << value;
  return stream.str();
}

bool isWhole(double value) {
  return std::isfinite(value) && std::abs(value) < 9.0e15 && std::floor(value) == value;
}

// Numbers stay numbers of the same kind when both ends are integers.
std::optional<ParameterValue> interpolate(const ParameterValue& from, const ParameterValue& to,
                                          double weight) {
  const auto number = [](const ParameterValue& value) -> std::optional<double> {
    if (const auto* as_int = std::get_if<std::int64_t>(&value)) return static_cast<double>(*as_int);
    if (const auto* as_double = std::get_if<double>(&value)) return *as_double;
    return std::nullopt;
  };
  const auto a = number(from);
  const auto b = number(to);
  if (!a || !b) return std::nullopt;
  const double mixed = *a + (*b - *a) * weight;
  if (std::holds_alternative<std::int64_t>(from) && std::holds_alternative<std::int64_t>(to)) {
    return ParameterValue{static_cast<std::int64_t>(std::llround(mixed))};
  }
  return ParameterValue{mixed};
}

Status fieldError(const std::string& context, const std::string& field, const std::string& reason) {
  return Status::error(context + ": " + field + ": " + reason);
}

}  // namespace

std::string toString(ScheduleVariable variable) {
  switch (variable) {
    case ScheduleVariable::SeparationPx: return "separation_px";
    case ScheduleVariable::RangeM: return "range_m";
  }
  return "unknown";
}

std::optional<ScheduleVariable> scheduleVariableFromString(const std::string& text) {
  if (text == "separation_px") return ScheduleVariable::SeparationPx;
  if (text == "range_m") return ScheduleVariable::RangeM;
  return std::nullopt;
}

std::size_t StageSchedule::stageIndexAt(double value) const {
  if (stages.empty()) return 0;
  const double x = progress(by, value);
  for (std::size_t i = 0; i + 1 < stages.size(); ++i) {
    if (!stages[i].until || x < progress(by, *stages[i].until)) return i;
  }
  return stages.size() - 1;
}

std::map<std::string, ParameterSet> StageSchedule::farthest() const {
  if (stages.empty()) return {};
  return stages.front().parameters;
}

std::map<std::string, ParameterSet> StageSchedule::evaluate(double value) const {
  if (stages.empty()) return {};
  if (!std::isfinite(value)) return farthest();
  const std::size_t index = stageIndexAt(value);
  std::map<std::string, ParameterSet> result = stages[index].parameters;
  if (blend <= 0.0) return result;

  // Find the boundary we are near, if any, and the stage on its other side.
  const double x = progress(by, value);
  const double half = 0.5 * blend;
  std::optional<std::size_t> lower;  // stage before the boundary
  double boundary = 0.0;
  if (index + 1 < stages.size() && stages[index].until) {
    const double b = progress(by, *stages[index].until);
    if (x > b - half) {
      lower = index;
      boundary = b;
    }
  }
  if (!lower && index > 0 && stages[index - 1].until) {
    const double b = progress(by, *stages[index - 1].until);
    if (x < b + half) {
      lower = index - 1;
      boundary = b;
    }
  }
  if (!lower) return result;

  const double weight = std::clamp((x - (boundary - half)) / blend, 0.0, 1.0);
  const auto& before = stages[*lower].parameters;
  const auto& after = stages[*lower + 1].parameters;
  for (auto& [owner, set] : result) {
    const auto before_owner = before.find(owner);
    const auto after_owner = after.find(owner);
    if (before_owner == before.end() || after_owner == after.end()) continue;
    for (const auto& [name, from] : before_owner->second.values()) {
      const auto to = after_owner->second.values().find(name);
      if (to == after_owner->second.values().end()) continue;
      if (const auto mixed = interpolate(from, to->second, weight)) set.set(name, *mixed);
    }
  }
  return result;
}

std::optional<std::string> StageSchedule::validate() const {
  if (!std::isfinite(blend) || blend < 0.0) return "blend must be a finite number >= 0";
  double smallest_gap = std::numeric_limits<double>::infinity();
  std::optional<double> previous;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const bool last = i + 1 == stages.size();
    const auto& until = stages[i].until;
    if (last) {
      if (until) return "stages[" + std::to_string(i) + "].until: the last stage applies to the end and takes no until";
      break;
    }
    if (!until) return "stages[" + std::to_string(i) + "].until: required on every stage but the last";
    if (!std::isfinite(*until) || *until < 0.0 || (by == ScheduleVariable::RangeM && *until <= 0.0)) {
      return "stages[" + std::to_string(i) + "].until: must be a finite number " +
             (by == ScheduleVariable::RangeM ? "> 0" : ">= 0");
    }
    if (previous) {
      const double gap = progress(by, *until) - progress(by, *previous);
      if (gap <= 0.0) {
        return "stages[" + std::to_string(i) + "].until: must " +
               (by == ScheduleVariable::RangeM ? "decrease (range shrinks" : "increase (separation grows") +
               " along the approach), got " + describe(*until) + " after " + describe(*previous);
      }
      smallest_gap = std::min(smallest_gap, gap);
    }
    previous = until;
  }
  if (blend > smallest_gap) {
    return "blend: " + describe(blend) + " exceeds the smallest gap between stage boundaries (" +
           describe(smallest_gap) + ")";
  }
  return std::nullopt;
}

Result<StageSchedule> stageScheduleFromJson(const QJsonObject& json, const std::string& context) {
  if (json.isEmpty()) return StageSchedule{};
  static const std::set<QString> known{QStringLiteral("by"), QStringLiteral("blend"), QStringLiteral("stages")};
  for (auto it = json.begin(); it != json.end(); ++it) {
    if (known.count(it.key()) == 0) {
      return fieldError(context, it.key().toStdString(), "unknown field (expected by, blend, stages)");
    }
  }
  StageSchedule schedule;
  if (!json.contains(QStringLiteral("stages"))) return fieldError(context, "stages", "missing");
  const QJsonValue stages_value = json.value(QStringLiteral("stages"));
  if (!stages_value.isArray()) return fieldError(context, "stages", "must be an array of stage objects");
  const QJsonArray stages = stages_value.toArray();
  if (stages.isEmpty()) return schedule;  // explicitly no schedule

  const QJsonValue by_value = json.value(QStringLiteral("by"));
  if (by_value.isUndefined()) return fieldError(context, "by", "missing (separation_px or range_m)");
  const auto by = by_value.isString() ? scheduleVariableFromString(by_value.toString().toStdString()) : std::nullopt;
  if (!by) return fieldError(context, "by", "must be \"separation_px\" or \"range_m\"");
  schedule.by = *by;

  if (json.contains(QStringLiteral("blend"))) {
    const QJsonValue blend = json.value(QStringLiteral("blend"));
    if (!blend.isDouble() || !std::isfinite(blend.toDouble()) || blend.toDouble() < 0.0) {
      return fieldError(context, "blend", "must be a number >= 0");
    }
    schedule.blend = blend.toDouble();
  }

  for (qsizetype i = 0; i < stages.size(); ++i) {
    const std::string stage_field = "stages[" + std::to_string(i) + "]";
    if (!stages[i].isObject()) return fieldError(context, stage_field, "must be an object");
    const QJsonObject stage_json = stages[i].toObject();
    ScheduleStage stage;
    for (auto it = stage_json.begin(); it != stage_json.end(); ++it) {
      const QString& key = it.key();
      if (key == QStringLiteral("until")) {
        if (!it.value().isDouble()) return fieldError(context, stage_field + ".until", "must be a number");
        stage.until = it.value().toDouble();
      } else if (key != QStringLiteral("parameters")) {
        return fieldError(context, stage_field + "." + key.toStdString(), "unknown field (expected until, parameters)");
      }
    }
    const QJsonValue parameters_value = stage_json.value(QStringLiteral("parameters"));
    if (parameters_value.isUndefined()) return fieldError(context, stage_field + ".parameters", "missing");
    if (!parameters_value.isObject()) {
      return fieldError(context, stage_field + ".parameters", "must be an object of \"owner.name\": value");
    }
    const QJsonObject parameters = parameters_value.toObject();
    for (auto it = parameters.begin(); it != parameters.end(); ++it) {
      const std::string key = it.key().toStdString();
      const std::string field = stage_field + ".parameters." + key;
      const auto dot = key.find('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) {
        return fieldError(context, field, "key must be \"<owner>.<name>\", e.g. \"fusion.separation_px\"");
      }
      const std::string owner = key.substr(0, dot);
      const std::string name = key.substr(dot + 1);
      const QJsonValue value = it.value();
      if (value.isBool()) {
        stage.parameters[owner].set(name, value.toBool());
      } else if (value.isDouble()) {
        const double number = value.toDouble();
        if (!std::isfinite(number)) return fieldError(context, field, "must be finite");
        if (isWhole(number)) {
          stage.parameters[owner].set(name, static_cast<std::int64_t>(number));
        } else {
          stage.parameters[owner].set(name, number);
        }
      } else if (value.isString()) {
        stage.parameters[owner].set(name, value.toString().toStdString());
      } else {
        return fieldError(context, field, "must be a number, a boolean or a string");
      }
    }
    schedule.stages.push_back(std::move(stage));
  }
  if (const auto problem = schedule.validate()) return Status::error(context + ": " + *problem);
  return schedule;
}

QJsonObject stageScheduleToJson(const StageSchedule& schedule) {
  QJsonObject json;
  json.insert(QStringLiteral("by"), QString::fromStdString(toString(schedule.by)));
  if (schedule.blend > 0.0) json.insert(QStringLiteral("blend"), schedule.blend);
  QJsonArray stages;
  for (const auto& stage : schedule.stages) {
    QJsonObject stage_json;
    if (stage.until) stage_json.insert(QStringLiteral("until"), *stage.until);
    QJsonObject parameters;
    for (const auto& [owner, set] : stage.parameters) {
      for (const auto& [name, value] : set.values()) {
        const QString key = QString::fromStdString(owner + "." + name);
        std::visit(
            [&](const auto& v) {
              using V = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<V, std::string>) {
                parameters.insert(key, QString::fromStdString(v));
              } else if constexpr (std::is_same_v<V, std::int64_t>) {
                parameters.insert(key, static_cast<qint64>(v));
              } else {
                parameters.insert(key, v);
              }
            },
            value);
      }
    }
    stage_json.insert(QStringLiteral("parameters"), parameters);
    stages.append(stage_json);
  }
  json.insert(QStringLiteral("stages"), stages);
  return json;
}

Result<StageSchedule> typedScheduleFor(
    StageSchedule schedule, const std::function<const ParameterSchema*(const std::string& owner)>& schema_for,
    const std::string& context, bool drop_unknown_owners) {
  for (std::size_t i = 0; i < schedule.stages.size(); ++i) {
    auto& parameters = schedule.stages[i].parameters;
    for (auto owner = parameters.begin(); owner != parameters.end();) {
      const ParameterSchema* schema = schema_for ? schema_for(owner->first) : nullptr;
      const std::string field_prefix = "stages[" + std::to_string(i) + "].parameters." + owner->first;
      if (schema == nullptr) {
        if (drop_unknown_owners) {
          owner = parameters.erase(owner);
          continue;
        }
        return fieldError(context, field_prefix, "no component \"" + owner->first + "\" takes parameters here");
      }
      ParameterSet typed;
      for (const auto& [name, value] : owner->second.values()) {
        const ParameterSpec* spec = findSpec(*schema, name);
        if (spec == nullptr)
          return fieldError(context, field_prefix + "." + name, "\"" + owner->first + "\" has no such parameter");
        auto checked = validateValue(*spec, value);
        if (!checked) return fieldError(context, field_prefix + "." + name, checked.error());
        typed.set(name, std::move(checked).value());
      }
      owner->second = std::move(typed);
      ++owner;
    }
  }
  return schedule;
}

}  // namespace docksight::core
