// MainWindow wiring against a live pipeline on a fake camera (with the real detector plugins):
// switching exposure to manual reaches the camera, a mask drawn on the video makes the
// detectors ignore that region, and closing the window during acquisition stops cleanly.
#include <QtTest>

#include <QMenu>
#include <QMenuBar>
#include <QPointer>
#include <QRadioButton>

#include "docksight/ui/panels/exposure_panel.hpp"
#include "docksight/ui/panels/tracker_panel.hpp"
#include "docksight/ui/session/result_dispatcher.hpp"
#include "docksight/ui/shell/health_bar.hpp"
#include "docksight/ui/shell/main_window.hpp"
#include "docksight/ui/video/video_panel.hpp"
#include "docksight/ui/video/video_view.hpp"
#include "fake_camera.hpp"

using namespace docksight;

namespace {

const cv::Point kSpotA(80, 120);
const cv::Point kSpotB(240, 120);

bool detectedNear(const core::FrameResult& result, const cv::Point& spot) {
  for (const auto& d : result.detections)
    if (std::hypot(d.centroid_px.x - spot.x, d.centroid_px.y - spot.y) < 4.0) return true;
  return false;
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<core::PluginRegistry> registry_;

  std::unique_ptr<ui::MainWindow> windowOnFakeCamera(std::shared_ptr<tests::FakeCamera::Log> log) {
    auto pipeline = tests::fakeCameraPipeline(*registry_, std::move(log), {kSpotA, kSpotB}, 50.0);
    if (!pipeline) qFatal("fake pipeline: %s", pipeline.error().c_str());
    auto window = std::make_unique<ui::MainWindow>(registry_);
    window->resize(1200, 800);
    window->show();
    core::Configuration configuration;
    configuration.source = "fake";
    const auto started = window->runSession(ui::PipelineSession::fromPipeline(std::move(pipeline).value(), configuration, registry_));
    if (!started) qFatal("start: %s", started.message().c_str());
    return window;
  }

 private Q_SLOTS:
  void initTestCase() {
    registry_ = ui::makeDefaultRegistry();
    QVERIFY2(registry_->find(core::PluginKind::Detector, "threshold") != nullptr,
             "the threshold detector plugin must be built");
  }

  // The menus come from the plugins' metadata: a submenu of the simulator's scenarios, an
  // Open... for the source opened from a directory, the live sources before the file ones.
  void menusFollowThePluginHints() {
    ui::MainWindow window(registry_);
    QMenu* source = nullptr;
    QMenu* file = nullptr;
    for (QAction* action : window.menuBar()->actions()) {
      if (action->text() == QStringLiteral("&Source")) source = action->menu();
      if (action->text() == QStringLiteral("&File")) file = action->menu();
    }
    QVERIFY(source && file);
    QStringList entries;
    QMenu* scenarios = nullptr;
    for (QAction* action : source->actions()) {
      entries << (action->isSeparator() ? QStringLiteral("--") : action->text());
      if (action->menu() && action->text() == QStringLiteral("Simulator")) scenarios = action->menu();
    }
    QVERIFY2(scenarios, qPrintable(entries.join(" | ")));
    const core::PluginInfo* simulator = registry_->find(core::PluginKind::Source, "simulator");
    const core::ParameterSpec* scenario = core::findSpec(simulator->schema, simulator->hints.menu_choices);
    QVERIFY(scenario);
    QCOMPARE(scenarios->actions().size(), static_cast<qsizetype>(scenario->choices.size()));
    QCOMPARE(scenarios->actions().front()->text(), QString::fromStdString(scenario->choices.front()));
    const qsizetype sequence = entries.indexOf(QStringLiteral("Sequence directory..."));
    const qsizetype separator = entries.indexOf(QStringLiteral("--"));
    QVERIFY2(sequence > separator && separator > entries.indexOf(QStringLiteral("Simulator")),
             qPrintable(entries.join(" | ")));
    bool open_sequence = false;
    for (QAction* action : file->actions())
      open_sequence = open_sequence || (action->text() == QStringLiteral("Open Sequence directory...") &&
                                        action->shortcut() == QKeySequence(QKeySequence::Open));
    QVERIFY(open_sequence);
  }

  // A source's timeout and failure show in the warnings list and count in the health line.
  void sourceErrorsAreShownAndCounted() {
    auto log = std::make_shared<tests::FakeCamera::Log>();
    log->time_out_at = 3;
    log->fail_at = 12;
    auto window = windowOnFakeCamera(log);
    QSignalSpy failed(&window->session()->runner(), &core::PipelineRunner::sourceFailed);
    QSignalSpy finished(&window->session()->runner(), &core::PipelineRunner::sourceFinished);
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 10000);
    QCOMPARE(failed.count(), 2);
    QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("no frame in time")));
    QVERIFY(finished.at(0).at(0).toString().contains(QStringLiteral("cable was pulled")));
    const auto contains = [&](const QString& text) {
      return window->trackerPanel()->events().filter(text).size() == 1;
    };
    QTRY_VERIFY_WITH_TIMEOUT(contains(QStringLiteral("source: fake camera: no frame in time")) &&
                                 contains(QStringLiteral("source: fake camera: the cable was pulled")),
                             5000);
    QTRY_VERIFY_WITH_TIMEOUT(window->healthBar()->text().contains(QStringLiteral("errors 2")), 5000);
    window->close();
  }

  // Results without a frame carry the last frame's sequence. A view that skips some of them
  // (the dispatcher's rate limit) still hears of each event once: the gap's note comes with the
  // first missing frame only and must not be lost with it.
  void eventsOfSkippedResultsWithoutAFrameReachTheViews() {
    auto log = std::make_shared<tests::FakeCamera::Log>();
    log->time_out_at = 5;
    log->time_outs = 40;
    log->fail_at = 60;
    auto window = windowOnFakeCamera(log);
    window->dispatcher()->setMaximumRate(2.0);
    QSignalSpy finished(&window->session()->runner(), &core::PipelineRunner::sourceFinished);
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(window->trackerPanel()->events().filter(QStringLiteral("no frame after frame")).size() == 1,
                             5000);
    QTest::qWait(600);  // a later dispatch does not repeat it
    QCOMPARE(window->trackerPanel()->events().filter(QStringLiteral("no frame after frame")).size(), 1);
    window->close();
  }

  void manualExposureReachesTheCamera() {
    auto log = std::make_shared<tests::FakeCamera::Log>();
    auto window = windowOnFakeCamera(log);
    QSignalSpy results(window->dispatcher(), &ui::ResultDispatcher::resultReady);
    QVERIFY(results.wait(5000));
    auto* exposure = window->exposurePanel();
    exposure->findChild<QRadioButton*>(QStringLiteral("exposureManual"))->click();
    exposure->requestExposure(1234.0);
    exposure->requestGain(6.5);
    QTRY_VERIFY_WITH_TIMEOUT(([&] {
                               std::lock_guard lock(log->mutex);
                               return !log->exposures_us.empty() && log->exposures_us.back() == 1234.0 &&
                                      !log->gains_db.empty() && log->gains_db.back() == 6.5;
                             }()),
                             5000);
    QVERIFY(window->session()->runner().exposureMode() == core::ExposureMode::Manual);
    // The applied exposure comes back on the frames and in the panel.
    QTRY_COMPARE_WITH_TIMEOUT(exposure->valueText(QStringLiteral("applied")), QStringLiteral("1.23 ms"), 5000);
    window->close();
  }

  void maskMakesTheDetectorsIgnoreThatRegion() {
    auto log = std::make_shared<tests::FakeCamera::Log>();
    auto window = windowOnFakeCamera(log);
    auto* view = window->videoPanel()->view();
    // Both spots are found before any mask.
    QTRY_VERIFY_WITH_TIMEOUT(view->result() && detectedNear(*view->result(), kSpotA) &&
                                 detectedNear(*view->result(), kSpotB),
                             5000);
    QVERIFY(view->isVisible() && view->width() > 100);
    view->setTool(ui::VideoTool::DrawMask);
    view->setBrushRadius(15.0);
    const QPoint at = view->imageToWidget(QPointF(kSpotA.x + 0.5, kSpotA.y + 0.5)).toPoint();
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY(view->ignoreMask().isIgnored(kSpotA.x, kSpotA.y));
    QVERIFY(!view->ignoreMask().isIgnored(kSpotB.x, kSpotB.y));
    // Spot A disappears from the detections; spot B stays.
    QTRY_VERIFY_WITH_TIMEOUT(view->result() && !detectedNear(*view->result(), kSpotA), 5000);
    for (int i = 0; i < 5; ++i) {
      QSignalSpy next(window->dispatcher(), &ui::ResultDispatcher::resultReady);
      QVERIFY(next.wait(3000));
      QVERIFY(!detectedNear(*view->result(), kSpotA));
      QVERIFY(detectedNear(*view->result(), kSpotB));
    }
    // Clearing the mask brings it back.
    view->clearIgnoreMask();
    QTRY_VERIFY_WITH_TIMEOUT(view->result() && detectedNear(*view->result(), kSpotA), 5000);
    window->close();
  }

  void closingDuringAcquisitionStopsCleanly() {
    auto log = std::make_shared<tests::FakeCamera::Log>();
    auto window = windowOnFakeCamera(log);
    core::PipelineRunner* runner = &window->session()->runner();
    QPointer<core::PipelineRunner> guard(runner);
    QSignalSpy available(runner, &core::PipelineRunner::resultAvailable);
    QVERIFY(available.wait(5000));
    QVERIFY(runner->isRunning());
    QVERIFY(window->close());
    QVERIFY(!runner->isRunning());
    // Nothing arrives after the stop, and the camera is no longer read.
    const int after_close = available.count();
    int grabs_after_close = 0;
    {
      std::lock_guard lock(log->mutex);
      grabs_after_close = log->grabs;
    }
    QVERIFY(!available.wait(300));  // no result for a while
    QCOMPARE(available.count(), after_close);
    {
      std::lock_guard lock(log->mutex);
      QCOMPARE(log->grabs, grabs_after_close);
    }
    window.reset();
    QVERIFY(guard.isNull());  // the runner went with the window
  }

  void badConfigurationKeepsTheWindowUsable() {
    auto window = std::make_unique<ui::MainWindow>(registry_);
    core::Configuration configuration;
    configuration.source = "no-such-source";
    QSignalSpy failed(window.get(), &ui::MainWindow::sessionFailed);
    QVERIFY(!window->runConfiguration(configuration));
    QCOMPARE(failed.count(), 1);
    QVERIFY(window->session() == nullptr);
    QVERIFY(window->close());
  }
};

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
