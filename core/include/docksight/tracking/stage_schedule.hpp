#pragma once
// The tracker's stage schedule: live parameters of any component (a detector, "fusion",
// "tracker", ...) changed from far to near as the docking approach progresses
// (ALGORITHMS section 5), driven by the tracked LED separation or by the estimated range.
//
// Configuration format (the "schedule" object of the configuration file):
//
//   {
//     "by": "separation_px",            // or "range_m"; required when "stages" is present
//     "blend": 10,                      // optional, >= 0, in the units of "by" (default 0)
//     "stages": [                       // far to near, at least one
//       {"until": 40,  "parameters": {"threshold.percentile": 99.0, "tracker.min_certainty": 0.2}},
//       {"until": 100, "parameters": {"threshold.percentile": 99.9, "fusion.separation_px": 6}},
//       {"parameters": {"threshold.percentile": 99.99}}
//     ]
//   }
//
// - Keys of "parameters" are "<owner>.<name>": the owner (a plugin id, "fusion" or "tracker") is
//   the text before the first dot, the parameter name the rest. Values are numbers, booleans or
//   strings; whole numbers are kept as integers (Int and Double parameters both accept them).
// - "until" is where the next stage takes over, in approach order: the separation grows as the
//   UUV closes, so with "separation_px" the untils increase; the range shrinks, so with
//   "range_m" they decrease. Every stage but the last has one; the last applies to the end.
// - A stage overrides only the parameters it names; the others keep their configured values.
// - "blend": within blend/2 either side of a boundary, numbers present in both neighbouring
//   stages are interpolated linearly (integers rounded) so that a jittering separation does
//   not flip parameters; booleans, strings and parameters named by one stage only switch at the
//   boundary. The blend may not exceed the smallest gap between boundaries.
// - An empty object and an explicit "stages": [] both mean no schedule. A configuration file
//   without "schedule" inherits the default configuration's (resources/config/default.json:
//   the report's far-to-near guidance, ALGORITHMS section 5).
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <QJsonObject>

#include "docksight/parameters.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

enum class ScheduleVariable { SeparationPx = 1, RangeM };

std::string toString(ScheduleVariable variable);
std::optional<ScheduleVariable> scheduleVariableFromString(const std::string& text);

struct ScheduleStage final {
  std::optional<double> until;                     // empty on the last stage only
  std::map<std::string, ParameterSet> parameters;  // overrides by owner, then name
};

struct StageSchedule final {
  ScheduleVariable by = ScheduleVariable::SeparationPx;
  double blend = 0.0;                // in the units of `by`
  std::vector<ScheduleStage> stages; // far to near

  bool empty() const { return stages.empty(); }
  // The stage in force at `value` of the schedule variable (0 when empty).
  std::size_t stageIndexAt(double value) const;
  // The overrides in force at `value`, by owner, blended near boundaries. Empty when the
  // schedule is empty.
  std::map<std::string, ParameterSet> evaluate(double value) const;
  // The overrides of the first (farthest) stage: what applies before the variable is known.
  std::map<std::string, ParameterSet> farthest() const;
  // Empty when the schedule is consistent (boundaries ordered, blend fits), otherwise why not.
  std::optional<std::string> validate() const;
};

// Parses the format above; `context` (e.g. "config.json: schedule") prefixes every message and
// each message names the offending field.
Result<StageSchedule> stageScheduleFromJson(const QJsonObject& json, const std::string& context);
QJsonObject stageScheduleToJson(const StageSchedule& schedule);

// Checks every override of every stage against its owner's schema and converts it to the
// parameter's type: a whole number written for a double parameter becomes a double, so that it
// blends continuously; integers blend rounded. `schema_for` returns nullptr for an owner it does
// not know, which is an error unless `drop_unknown_owners` (a shipped default schedule, whose
// stages for a component the pipeline lacks are dropped). Interpolated values lie between stage
// values, so checking the stage values suffices.
Result<StageSchedule> typedScheduleFor(
    StageSchedule schedule, const std::function<const ParameterSchema*(const std::string& owner)>& schema_for,
    const std::string& context, bool drop_unknown_owners = false);

}  // namespace docksight::core
