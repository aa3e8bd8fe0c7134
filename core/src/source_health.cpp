#include "docksight/source_health.hpp"

namespace docksight::core {

std::vector<std::string> healthChangeEvents(const std::string& source, const SourceHealth& before,
                                            const SourceHealth& after) {
  std::vector<std::string> events;
  if (before.connected && !after.connected)
    events.push_back("source '" + source + "' disconnected" +
                     (after.last_error.empty() ? std::string() : ": " + after.last_error));
  if (after.reconnects > before.reconnects)
    events.push_back("source '" + source + "' reconnected (reconnection " + std::to_string(after.reconnects) + ")");
  return events;
}

std::string healthSummary(const SourceHealth& health) {
  std::string text = health.connected ? "connected" : "DISCONNECTED";
  if (!health.reported) return text;
  text += ", " + std::to_string(health.frames) + " frames";
  text += ", " + std::to_string(health.dropped) + " dropped";
  text += ", " + std::to_string(health.incomplete) + " incomplete";
  text += ", " + std::to_string(health.timeouts) + " timeouts";
  text += ", " + std::to_string(health.reconnects) + " reconnects";
  return text;
}

}  // namespace docksight::core
