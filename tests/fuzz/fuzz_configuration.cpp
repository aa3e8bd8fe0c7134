// A configuration file (the layout of resources/config/default.json), laid over nothing as a
// user's file would be. An accepted configuration must survive being saved: what
// configurationToJson writes reads back to the same JSON.
#include "docksight/config.hpp"
#include "docksight/io/json_file.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto json = core::parseJsonObject(fuzz::bytes(data, size), "config.json");
  if (!json) return 0;
  // A base directory that does not exist: relative model paths are resolved, never opened.
  const std::string base_directory = "/nonexistent/docksight-fuzz";
  auto configuration = core::configurationFromJson(json.value(), "config.json", base_directory);
  if (!configuration) return 0;
  const QJsonObject saved = core::configurationToJson(configuration.value());
  auto reread = core::configurationFromJson(saved, "saved config.json", base_directory);
  fuzz::require(reread.isOk(), "a saved configuration reads back");
  fuzz::require(core::configurationToJson(reread.value()) == saved, "a saved configuration reads back unchanged");
  return 0;
}
