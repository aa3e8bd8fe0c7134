#include "simulate_cover.hpp"

#include <cstdio>

namespace docksight::cli {

void addCoverOption(QCommandLineParser& parser) {
  parser.addOption({"cover",
                    "Cover the lens over scenario time FROM-TO seconds (e.g. 2-3.5): those frames are dark and "
                    "no LED is visible in their truth. With --rig, CAMERA: names the rig camera covered. "
                    "Repeatable.",
                    "[camera:]from-to"});
}

bool parseCoverOptions(const QCommandLineParser& parser, CoverOptions& covers) {
  for (const QString& value : parser.values("cover")) {
    const std::string text = value.trimmed().toStdString();
    const auto colon = text.find(':');
    auto interval = core::parseCoverInterval(colon == std::string::npos ? text : text.substr(colon + 1));
    if (!interval) {
      std::fprintf(stderr, "simulate: --cover %s\n", interval.error().c_str());
      return false;
    }
    if (colon == std::string::npos) {
      covers.unnamed.push_back(interval.value());
      continue;
    }
    const std::string camera = text.substr(0, colon);
    if (camera.empty()) {
      std::fprintf(stderr, "simulate: --cover '%s': the camera name before ':' is empty\n", text.c_str());
      return false;
    }
    covers.by_camera[camera].push_back(interval.value());
  }
  return true;
}

}  // namespace docksight::cli
