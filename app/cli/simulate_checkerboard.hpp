#pragma once
// `simulate --scenario checkerboard`: the board options and the checkerboard run, apart from
// the UUV scenarios' path through command_simulate.cpp.
#include <QCommandLineParser>

#include "docksight/camera_model.hpp"
#include "docksight/simulator/simulation_run.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::cli {

inline constexpr const char* kCheckerboardScenario = "checkerboard";

// Adds --pattern and --square-mm.
void addCheckerboardOptions(QCommandLineParser& parser);
// Exit code 2 with a message when a board option is given to another scenario; -1 otherwise.
int refuseCheckerboardOptions(const QCommandLineParser& parser);
// Renders the checkerboard scenario with the shared options already parsed into `options`.
int runCheckerboardSimulate(const QCommandLineParser& parser, const core::SimulationRunOptions& options,
                            const core::CameraModel& camera, const core::UuvModel& uuv);

}  // namespace docksight::cli
