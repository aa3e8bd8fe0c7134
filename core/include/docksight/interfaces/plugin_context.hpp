#pragma once
// The narrow context a host hands to a plugin factory: where shared resources live and where to
// log. No global object pool: a plugin gets exactly this.
#include <functional>
#include <string>

namespace docksight::core {

enum class LogLevel { Debug = 1, Info, Warning, Error };

struct PluginContext final {
  std::string resource_dir;  // resources/ of the build tree or share/docksight of an install
  std::function<void(LogLevel, const std::string&)> log;

  void info(const std::string& message) const { if (log) log(LogLevel::Info, message); }
  void warning(const std::string& message) const { if (log) log(LogLevel::Warning, message); }
};

// Bumped whenever any interface below changes incompatibly; every plugin's metadata states the
// api_version it was built against and the registry refuses others.
inline constexpr int kPluginApiVersion = 2;

}  // namespace docksight::core
