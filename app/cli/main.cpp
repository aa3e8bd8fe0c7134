// docksight-cli: DockSight's command-line front end. `docksight-cli <command> [options]`.
#include <cstdio>
#include <exception>
#include <map>

#include <QCoreApplication>
#include <QStringList>

#include "commands.hpp"

namespace {

struct Command {
  int (*run)(const QStringList&);
  const char* summary;
};

const std::map<QString, Command>& commands() {
  static const std::map<QString, Command> table{
      {"plugins", {docksight::cli::runPluginsCommand, "list loaded plugins and rejected ones with the reason"}},
      {"simulate", {docksight::cli::runSimulateCommand, "render a simulator scenario into a sequence directory"}},
      {"process", {docksight::cli::runProcessCommand, "run the pipeline on a sequence or the live simulator"}},
      {"eval", {docksight::cli::runEvalCommand, "compare the pipeline's poses with a sequence's ground truth"}},
      {"record", {docksight::cli::runRecordCommand, "run the pipeline on a source and record frames and results"}},
      {"compare", {docksight::cli::runCompareCommand, "compare two results CSVs frame by frame"}},
      {"codes", {docksight::cli::runCodesCommand, "design flash codes for the LEDs of a flashing vehicle"}},
      {"listen", {docksight::cli::runListenCommand, "receive and print the pose datagrams of a udp output"}},
      {"study", {docksight::cli::runStudyCommand,
                 "docking studies: many closed-loop simulator runs and the tracker's error model (--merge)"}},
      {"calibrate", {docksight::cli::runCalibrateCommand,
                     "fit the camera model and LED positions to sequences with truth, or (--checkerboard) to views "
                     "of a checkerboard in water"}},
  };
  return table;
}

void printUsage(std::FILE* out) {
  std::fprintf(out,
               "Usage: docksight-cli <command> [options]\n"
               "DockSight optical docking tracker, command-line tools.\n\n"
               "Commands:\n");
  for (const auto& [name, command] : commands())
    std::fprintf(out, "  %-10s %s\n", qPrintable(name), command.summary);
  std::fprintf(out, "\nRun 'docksight-cli <command> --help' for a command's options.\n");
}

}  // namespace

int main(int argc, char* argv[]) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("docksight-cli");
  QCoreApplication::setApplicationVersion(DOCKSIGHT_VERSION);
  const QStringList arguments = QCoreApplication::arguments();
  if (arguments.size() < 2) {
    printUsage(stderr);
    return 2;
  }
  const QString name = arguments.at(1);
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(stdout);
    return 0;
  }
  if (name == "--version") {
    std::printf("docksight-cli %s\n", DOCKSIGHT_VERSION);
    return 0;
  }
  const auto it = commands().find(name);
  if (it == commands().end()) {
    std::fprintf(stderr, "docksight-cli: unknown command '%s'\n\n", qPrintable(name));
    printUsage(stderr);
    return 2;
  }
  QStringList command_arguments = arguments.mid(1);
  command_arguments[0] = "docksight-cli " + name;
  // The commands report every error they expect; this is the last line for what they do not.
  try {
    return it->second.run(command_arguments);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "docksight-cli %s: internal error: %s\n", qPrintable(name), e.what());
    return 1;
  }
}
