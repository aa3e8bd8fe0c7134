#pragma once
// The conditions an operator must not miss (the tracker Lost, the camera disconnected, the
// recorder overflowing, identification ambiguous) and which of them are still to be shown.
// A condition shows from the moment it becomes active until it clears or the operator
// acknowledges it; an acknowledged condition shows again only when it clears and comes back.
// The recorder overflow has no clearing condition of its own: acknowledging it ends it, and a
// further overflow raises it again. UI-free: the tracker panel's banner and the status bar
// read it.
#include <map>
#include <string>
#include <vector>

namespace docksight::ui {

enum class AlarmKind { Lost = 1, SourceDisconnected, RecorderOverflow, IdentificationAmbiguous };

std::string toString(AlarmKind kind);

struct Alarm final {
  AlarmKind kind = AlarmKind::Lost;
  std::string reason;
};

class AlarmConditions final {
 public:
  // Sets whether the condition holds now, with its reason; true when what is shown changed.
  bool set(AlarmKind kind, bool active, const std::string& reason = {});
  // Raises a condition again even if it is active (a further recorder overflow).
  bool raise(AlarmKind kind, const std::string& reason);
  // Hides every condition shown now; true when something was shown.
  bool acknowledge();
  void clear();

  bool isActive(AlarmKind kind) const;
  // Active and not acknowledged, in AlarmKind order.
  std::vector<Alarm> shown() const;

 private:
  struct Condition {
    std::string reason;
    bool acknowledged = false;
  };
  std::map<AlarmKind, Condition> active_;
};

}  // namespace docksight::ui
