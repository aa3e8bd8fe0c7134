// SceneView (VTK through DockSight's Qt 6 bridge): the UUV at the pose, the ghost at the truth,
// the uncertainty ellipsoid, the homing ray and the trails. Needs OpenGL (xvfb-run).
#include <QtTest>

#include "docksight/io/model_files.hpp"
#include "docksight/ui/scene/scene_view.hpp"
#include "docksight/units.hpp"
#include "gl_test_main.hpp"
#include "scene_pixels.hpp"

using namespace docksight;

namespace {

core::Pose poseAt(double xi, double mu, double nu) {
  core::Pose pose;
  pose.position_m = {xi, mu, nu};
  pose.yaw_rad = core::degToRad(150.0);
  return pose;
}

core::FrameResult resultWithPose(const core::Pose& pose) {
  core::FrameResult result;
  core::PoseSolution solution;
  solution.valid = true;
  solution.pose = pose;
  result.measurement = solution;
  return result;
}

}  // namespace

class TestSceneView : public QObject {
  Q_OBJECT

 private:
  core::CameraModel camera_{696, 520, 348.0, 260.0, 956.0, 956.0};
  core::UuvModel uuv_;

  void prepare(ui::SceneView& view) {
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setModels(camera_, uuv_);
  }

 private Q_SLOTS:
  void initTestCase() {
    auto uuv = core::loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/iver2-5led.json");
    QVERIFY2(uuv.isOk(), uuv.isOk() ? "" : uuv.error().c_str());
    uuv_ = uuv.value();
  }

  void rendersTheSceneNotBlack() {
    ui::SceneView view;
    prepare(view);
    const QImage image = view.grabFramebuffer();
    QVERIFY(view.isGraphicsReady());
    QVERIFY(view.renderedFrames() >= 1);
    QCOMPARE(image.size(), view.size() * view.devicePixelRatio());
    // Background gradient, frustum and range rings: far more than one colour, and not black.
    QVERIFY(tests::distinctColours(image, image.rect()) > 8);
    QVERIFY(tests::countPixels(image, image.rect(), [](const QColor& c) { return c.lightness() > 40; }) > 1000);
    QCOMPARE(tests::countPixels(image, image.rect(), tests::isHullOrange), 0);
  }

  void hullIsDrawnAtThePose_data() {
    QTest::addColumn<double>("xi");
    QTest::addColumn<double>("mu");
    QTest::newRow("near, ahead") << 4.0 << 0.0;
    QTest::newRow("far, to the side") << 9.0 << 1.5;
  }
  void hullIsDrawnAtThePose() {
    QFETCH(double, xi);
    QFETCH(double, mu);
    ui::SceneView view;
    prepare(view);
    view.showResult(resultWithPose(poseAt(xi, mu, 0.3)));
    QVERIFY(view.uuvShown());
    QVERIFY(!view.ghostShown());
    QCOMPARE(view.trailPoints(), std::size_t{1});
    const QImage image = view.grabFramebuffer();
    QVERIFY2(tests::countPixels(image, image.rect(), tests::isHullOrange) > 50,
             qPrintable(QString::number(tests::countPixels(image, image.rect(), tests::isHullOrange))));
    // No pose: no hull.
    view.showResult(core::FrameResult{});
    QVERIFY(!view.uuvShown());
    const QImage empty = view.grabFramebuffer();
    QCOMPARE(tests::countPixels(empty, empty.rect(), tests::isHullOrange), 0);
  }

  void truthIsAGhost() {
    ui::SceneView view;
    prepare(view);
    core::FrameResult result;
    auto frame = std::make_shared<core::Frame>();
    auto truth = std::make_shared<core::GroundTruth>();
    truth->pose = poseAt(5.0, -0.5, 0.2);
    frame->truth = truth;
    result.frame = frame;
    view.showResult(result);
    QVERIFY(view.ghostShown());
    QVERIFY(!view.uuvShown());
    const QImage image = view.grabFramebuffer();
    QVERIFY(tests::countPixels(image, image.rect(), tests::isGhostCyan) > 30);
  }

  void ellipsoidFromTheCovariance_data() {
    QTest::addColumn<double>("sd_xi");
    QTest::addColumn<double>("sd_mu");
    QTest::addColumn<double>("sd_nu");
    QTest::newRow("range dominated") << 0.30 << 0.05 << 0.04;
    QTest::newRow("round") << 0.10 << 0.10 << 0.10;
  }
  void ellipsoidFromTheCovariance() {
    QFETCH(double, sd_xi);
    QFETCH(double, sd_mu);
    QFETCH(double, sd_nu);
    ui::SceneView view;
    prepare(view);
    core::FrameResult result = resultWithPose(poseAt(6.0, 0.0, 0.0));
    core::Matrix6d covariance = core::Matrix6d::Identity() * 1e-4;
    covariance(0, 0) = sd_xi * sd_xi;
    covariance(1, 1) = sd_mu * sd_mu;
    covariance(2, 2) = sd_nu * sd_nu;
    result.measurement->covariance = covariance;
    view.showResult(result);
    QVERIFY(view.ellipsoidShown());
    std::array<double, 3> expected{2 * sd_xi, 2 * sd_mu, 2 * sd_nu};
    std::sort(expected.begin(), expected.end(), std::greater<>());
    const auto axes = view.ellipsoidSemiAxes_m();
    for (std::size_t i = 0; i < 3; ++i) QVERIFY(std::abs(axes[i] - expected[i]) < 1e-9);
    // Without a covariance there is nothing to draw.
    view.showResult(resultWithPose(poseAt(6.0, 0.0, 0.0)));
    QVERIFY(!view.ellipsoidShown());
  }

  void homingShowsARay() {
    ui::SceneView view;
    prepare(view);
    core::FrameResult result;
    core::PoseSolution homing;
    homing.homing_only = true;
    homing.bearing_rad = core::degToRad(5.0);
    result.measurement = homing;
    view.showResult(result);
    QVERIFY(view.homingRayShown());
    QVERIFY(!view.uuvShown());
  }

  void trailsGrowAndRestart() {
    ui::SceneView view;
    prepare(view);
    for (int i = 0; i < 10; ++i) {
      core::FrameResult result = resultWithPose(poseAt(10.0 - 0.5 * i, 0.0, 0.0));
      result.timestamp_ns = i * 100'000'000LL;
      view.showResult(result);
    }
    QCOMPARE(view.trailPoints(), std::size_t{10});
    core::FrameResult restart = resultWithPose(poseAt(10.0, 0.0, 0.0));
    restart.timestamp_ns = 0;
    view.showResult(restart);
    QCOMPARE(view.trailPoints(), std::size_t{1});
    view.clearTrails();
    QCOMPARE(view.trailPoints(), std::size_t{0});
  }

  void presetsAndMouseKeepRendering() {
    ui::SceneView view;
    prepare(view);
    view.showResult(resultWithPose(poseAt(6.0, 0.0, 0.0)));
    for (auto preset : {ui::ScenePreset::Oblique, ui::ScenePreset::FromCamera, ui::ScenePreset::Side,
                        ui::ScenePreset::Top, ui::ScenePreset::Fit}) {
      view.setPreset(preset);
      const QImage image = view.grabFramebuffer();
      QVERIFY(tests::countPixels(image, image.rect(), tests::isHullOrange) > 0);
    }
    view.setPreset(ui::ScenePreset::Oblique);
    const QImage before = view.grabFramebuffer();
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(300, 200));
    QTest::mouseMove(&view, QPoint(360, 230));
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(360, 230));
    const QImage after = view.grabFramebuffer();
    QVERIFY(before != after);  // the orbit moved the view
  }
};

DOCKSIGHT_GL_TEST_MAIN(TestSceneView)
#include "tst_scene_view.moc"
