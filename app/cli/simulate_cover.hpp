#pragma once
// simulate --cover [CAMERA:]FROM-TO (repeatable): the lens covered over scenario time
// [FROM, TO) s, frames rendered dark (lens_cover.hpp). Without --rig the one camera is
// covered and no CAMERA is given; with --rig each cover names the rig camera it covers.
#include <map>
#include <string>
#include <vector>

#include <QCommandLineParser>

#include "docksight/simulator/lens_cover.hpp"

namespace docksight::cli {

struct CoverOptions final {
  std::vector<core::CoverInterval> unnamed;                             // no CAMERA: prefix
  std::map<std::string, std::vector<core::CoverInterval>> by_camera;  // CAMERA:FROM-TO
};

void addCoverOption(QCommandLineParser& parser);
// After parser.process(): the covers given, or false after printing why one is malformed.
bool parseCoverOptions(const QCommandLineParser& parser, CoverOptions& covers);

}  // namespace docksight::cli
