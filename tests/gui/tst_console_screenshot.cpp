// The console's screenshot on the simulator: the whole window captured (3-D view included), the
// video view showing the LEDs with coloured overlay marks and the 3-D view showing the hull.
// Then the `docksight` executable's own --screenshot / --quit-after-s / --summary run.
// Needs OpenGL (xvfb-run).
#include <QtTest>

#include <QProcess>
#include <QTemporaryDir>

#include "docksight/ui/scene/scene_panel.hpp"
#include "docksight/ui/scene/scene_view.hpp"
#include "docksight/ui/session/result_dispatcher.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/main_window.hpp"
#include "docksight/ui/shell/window_capture.hpp"
#include "docksight/ui/video/video_panel.hpp"
#include "docksight/ui/video/video_view.hpp"
#include "gl_test_main.hpp"
#include "scene_pixels.hpp"

using namespace docksight;

namespace {

QRect regionOf(QWidget* widget, QWidget* window) {
  return QRect(widget->mapTo(window, QPoint(0, 0)), widget->size());
}

bool foundByBoth(const core::FrameResult& result) {
  bool threshold = false;
  bool gradient = false;
  for (const auto& d : result.detections) {
    threshold = threshold || d.foundBy("threshold");
    gradient = gradient || d.foundBy("gradient");
  }
  return threshold && gradient;
}

}  // namespace

class TestConsoleScreenshot : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void windowShowsLedsMarksAndHull() {
    ui::MainWindow window(ui::makeDefaultRegistry());
    window.resize(1600, 1000);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto defaults = ui::consoleDefaultConfiguration();  // simulator, docking scenario
    QVERIFY2(defaults.isOk(), defaults.isOk() ? "" : defaults.error().c_str());
    core::Configuration configuration = std::move(defaults).value();
    configuration.parameters["simulator"].insert(QStringLiteral("real_time"), false);
    const auto started = window.runConfiguration(configuration);
    QVERIFY2(started.isOk(), started.message().c_str());

    auto* video = window.videoPanel()->view();
    auto* scene = window.scenePanel()->view();
    // Wait for a tracked frame (the exposure then holds the LEDs bright in their band) where
    // both detectors found LEDs and the UUV is in the 3-D view.
    QTRY_VERIFY_WITH_TIMEOUT(video->result() && video->result()->state == core::TrackerState::Tracking &&
                                 foundByBoth(*video->result()) && (scene->uuvShown() || scene->ghostShown()),
                             60000);
    // Freeze the views on that frame: once the pipeline stops, nothing replaces it.
    window.stopSession();
    QVERIFY(foundByBoth(*video->result()));
    QTest::qWait(100);
    const QImage shot = ui::captureWindow(&window);
    QVERIFY(!shot.isNull());
    QCOMPARE(shot.size(), window.size());
    const QString path = QStringLiteral(DOCKSIGHT_BINARY_DIR) + QStringLiteral("/tests/console-screenshot.png");
    QVERIFY(shot.save(path));
    qInfo("screenshot: %s", qPrintable(path));

    const QRect video_region = regionOf(video, &window);
    const QRect scene_region = regionOf(scene, &window);
    const int green = tests::countPixels(shot, video_region, tests::isMarkGreen);
    const int yellow = tests::countPixels(shot, video_region, tests::isMarkYellow);
    qInfo("video view: %d green and %d yellow overlay pixels", green, yellow);
    QVERIFY(green > 20);
    QVERIFY(yellow > 20);
    // The frame itself: bright LED pixels among the dark water.
    QVERIFY(tests::countPixels(shot, video_region, [](const QColor& c) { return c.lightness() > 200; }) > 3);

    const int hull = tests::countPixels(shot, scene_region, tests::isHullOrange);
    const int ghost = tests::countPixels(shot, scene_region, tests::isGhostCyan);
    const int colours = tests::distinctColours(shot, scene_region);
    qInfo("3-D view: %d hull, %d ghost pixels, %d distinct colours", hull, ghost, colours);
    QVERIFY(hull + ghost > 30);
    QVERIFY(colours > 8);
    QVERIFY(!window.session()->runner().isRunning());
    window.close();
  }

  void consoleExecutableSavesAScreenshot() {
    QTemporaryDir directory;
    QVERIFY(directory.isValid());
    const QString png = directory.filePath(QStringLiteral("console.png"));
    QProcess console;
    console.setProcessChannelMode(QProcess::SeparateChannels);
    console.start(QStringLiteral(DOCKSIGHT_CONSOLE_EXECUTABLE),
                  {QStringLiteral("--source"), QStringLiteral("simulator"), QStringLiteral("--quit-after-s"),
                   QStringLiteral("6"), QStringLiteral("--screenshot"), png, QStringLiteral("--summary"),
                   // Not the user's remembered layout and session: this run must not depend on them.
                   QStringLiteral("--settings"), directory.filePath(QStringLiteral("docksight.ini"))});
    QVERIFY(console.waitForStarted(10000));
    QVERIFY(console.waitForFinished(120000));
    const QString out = QString::fromLocal8Bit(console.readAllStandardOutput());
    const QString err = QString::fromLocal8Bit(console.readAllStandardError());
    QVERIFY2(console.exitStatus() == QProcess::NormalExit && console.exitCode() == 0, qPrintable(err));
    QVERIFY2(out.contains(QStringLiteral("screenshot saved to")), qPrintable(out));
    int summary_lines = 0;
    for (const QString& line : out.split(QLatin1Char('\n')))
      if (line.startsWith(QStringLiteral("t=")) || line.startsWith(QStringLiteral("waiting"))) ++summary_lines;
    QVERIFY2(summary_lines >= 3, qPrintable(out));
    QImage image(png);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() >= 800 && image.height() >= 600);
    QVERIFY(tests::distinctColours(image, image.rect()) > 50);
  }
};

DOCKSIGHT_GL_TEST_MAIN(TestConsoleScreenshot)
#include "tst_console_screenshot.moc"
