#include "docksight/ui/session/alarm_conditions.hpp"

namespace docksight::ui {

std::string toString(AlarmKind kind) {
  switch (kind) {
    case AlarmKind::Lost: return "LOST";
    case AlarmKind::SourceDisconnected: return "CAMERA DISCONNECTED";
    case AlarmKind::RecorderOverflow: return "RECORDER OVERFLOW";
    case AlarmKind::IdentificationAmbiguous: return "IDENTIFICATION AMBIGUOUS";
  }
  return "ALARM";
}

bool AlarmConditions::set(AlarmKind kind, bool active, const std::string& reason) {
  const auto found = active_.find(kind);
  if (!active) {
    if (found == active_.end()) return false;
    const bool was_shown = !found->second.acknowledged;
    active_.erase(found);
    return was_shown;
  }
  if (found == active_.end()) {
    active_[kind] = Condition{reason, false};
    return true;
  }
  // Still active: a new reason replaces the old one only while shown (an acknowledged
  // condition stays quiet).
  if (found->second.acknowledged || reason.empty() || found->second.reason == reason) return false;
  found->second.reason = reason;
  return true;
}

bool AlarmConditions::raise(AlarmKind kind, const std::string& reason) {
  active_[kind] = Condition{reason, false};
  return true;
}

bool AlarmConditions::acknowledge() {
  bool any = false;
  for (auto it = active_.begin(); it != active_.end();) {
    if (!it->second.acknowledged) any = true;
    if (it->first == AlarmKind::RecorderOverflow) {
      it = active_.erase(it);
      continue;
    }
    it->second.acknowledged = true;
    ++it;
  }
  return any;
}

void AlarmConditions::clear() { active_.clear(); }

bool AlarmConditions::isActive(AlarmKind kind) const { return active_.count(kind) > 0; }

std::vector<Alarm> AlarmConditions::shown() const {
  std::vector<Alarm> alarms;
  for (const auto& [kind, condition] : active_)
    if (!condition.acknowledged) alarms.push_back(Alarm{kind, condition.reason});
  return alarms;
}

}  // namespace docksight::ui
