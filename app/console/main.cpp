// docksight: the operator console. Parses the command line, builds the pipeline the options
// describe (resources/config/default.json with console.json over it: the simulator's docking
// scenario in real time) and shows the window.
// Unattended runs: --quit-after-s N quits after N seconds, --screenshot FILE saves the whole
// window first, --summary prints a line of tracker state and pose every second.
// --replay DIR opens a recording as File > Open recording... does (the configuration it was
// made with, the recorded results beside the new ones) instead of the configured source.
// The window's layout, view presets, last source and last configuration are remembered
// (QSettings DockSight/docksight); the command line wins over them, --reset-layout forgets them.
#include <cstdio>
#include <memory>

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include "docksight/stop_signals.hpp"
#include "docksight/ui/session/pipeline_session.hpp"
#include "docksight/ui/session/result_dispatcher.hpp"
#include "docksight/ui/session/result_summary.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/console_settings.hpp"
#include "docksight/ui/shell/main_window.hpp"
#include "docksight/ui/shell/surface_format.hpp"
#include "docksight/ui/shell/window_capture.hpp"
#include "docksight/ui/video/video_panel.hpp"
#include "docksight/ui/video/video_view.hpp"

namespace {

bool saveScreenshot(QWidget* window, const std::string& path) {
  const QImage image = docksight::ui::captureWindow(window);
  if (image.isNull() || !image.save(QString::fromStdString(path))) {
    std::fprintf(stderr, "docksight: could not save the screenshot to %s\n", path.c_str());
    return false;
  }
  std::printf("screenshot saved to %s (%d x %d)\n", path.c_str(), image.width(), image.height());
  std::fflush(stdout);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  docksight::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("DockSight"));
  QApplication::setApplicationName(QStringLiteral("docksight"));
  QApplication::setApplicationVersion(QStringLiteral(DOCKSIGHT_VERSION));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("DockSight operator console"));
  parser.addHelpOption();
  parser.addVersionOption();
  docksight::ui::addConsoleOptions(parser);
  parser.addOption({"replay", "Replay the recording in DIR (as File > Open recording...) instead of running the source.",
                    "dir"});
  parser.process(app);
  // The plugins first: which source takes --input or --scenario is in their metadata.
  const auto registry = docksight::ui::makeDefaultRegistry();
  const auto settings = docksight::ui::consoleSettingsFrom(parser);
  auto options = docksight::ui::consoleOptionsFrom(parser, *registry, settings->rememberedSession());
  if (!options) {
    std::fprintf(stderr, "docksight: %s\n", options.error().c_str());
    return 2;
  }
  if (options->reset_layout) settings->reset();
  for (const auto& warning : options->warnings) std::fprintf(stderr, "docksight: %s\n", warning.c_str());

  docksight::ui::MainWindow window(registry, settings);
  window.show();
  const auto started = parser.isSet("replay") ? window.openRecording(parser.value("replay"))
                                              : window.runConfiguration(options->configuration);
  if (!started) {
    std::fprintf(stderr, "docksight: %s\n", started.message().c_str());
    if (options->quit_after_s) return 1;  // unattended: nothing to look at
  }

  int exit_code = 0;
  // SIGINT/SIGTERM close the window as Quit does: the pipeline stops cleanly, the screenshot
  // (if asked for) is taken.
  docksight::core::installStopSignals();
  QTimer signal_timer;
  QObject::connect(&signal_timer, &QTimer::timeout, &window, [&] {
    if (!docksight::core::stopRequested()) return;
    signal_timer.stop();
    if (options->screenshot_path && !saveScreenshot(&window, *options->screenshot_path)) exit_code = 1;
    options->screenshot_path.reset();
    window.close();
  });
  signal_timer.start(100);
  QTimer summary_timer;
  if (options->summary) {
    QObject::connect(&summary_timer, &QTimer::timeout, &window, [&window, painted = std::uint64_t{0}]() mutable {
      auto* session = window.session();
      if (session == nullptr) return;
      const auto result = session->runner().latestResult();
      // Video frames actually painted in the last second, beside the results handed to the views.
      const std::uint64_t now_painted = window.videoPanel()->view()->paintedFrames();
      const std::uint64_t painted_per_s = now_painted - painted;
      painted = now_painted;
      if (!result) {
        std::printf("waiting for the first frame\n");
      } else {
        std::printf("%s  painted %llu/s\n",
                    docksight::ui::summaryLine(*result, session->runner().counters(),
                                               window.dispatcher()->dispatchRate())
                        .c_str(),
                    static_cast<unsigned long long>(painted_per_s));
      }
      std::fflush(stdout);
    });
    summary_timer.start(1000);
  }
  if (options->quit_after_s) {
    QTimer::singleShot(static_cast<int>(*options->quit_after_s * 1000.0), &window, [&] {
      if (options->screenshot_path && !saveScreenshot(&window, *options->screenshot_path)) exit_code = 1;
      options->screenshot_path.reset();
      window.close();
    });
  }
  const int app_code = app.exec();
  if (options->screenshot_path) saveScreenshot(&window, *options->screenshot_path);
  window.stopSession();
  if (exit_code != 0) return exit_code;
  return docksight::core::stopRequested() ? docksight::core::stopExitCode() : app_code;
}
