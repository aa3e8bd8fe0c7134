#pragma once
// docksight-cli subcommands. Each takes the arguments after the subcommand name (argument 0
// is "docksight-cli <command>") and returns the process exit code.
#include <QStringList>

namespace docksight::cli {

int runPluginsCommand(const QStringList& arguments);
int runSimulateCommand(const QStringList& arguments);
int runProcessCommand(const QStringList& arguments);
int runEvalCommand(const QStringList& arguments);
int runRecordCommand(const QStringList& arguments);
int runCompareCommand(const QStringList& arguments);
int runListenCommand(const QStringList& arguments);
int runCalibrateCommand(const QStringList& arguments);
int runStudyCommand(const QStringList& arguments);
int runCodesCommand(const QStringList& arguments);
// calibrate --checkerboard DIR ...: the in-water checkerboard fit (command_calibrate_checkerboard.cpp);
// calibrate forwards to it when its arguments hold --checkerboard.
int runCheckerboardCalibrationCommand(const QStringList& arguments);

}  // namespace docksight::cli
