// The in-water checkerboard calibration on simulated flat-port cameras: the refractive fit gives
// the camera back, OpenCV's pinhole fit matches the boards' corners as well but misplaces the
// edge of the field at docking ranges, and bad input is refused with the reason.
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "docksight/calibration/checkerboard_calibration.hpp"
#include "docksight/calibration/checkerboard_views.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/simulator/checkerboard_poses.hpp"
#include "docksight/simulator/checkerboard_renderer.hpp"
#include "docksight/simulator/checkerboard_run.hpp"

using namespace docksight::core;

namespace {

// The report's camera at half resolution behind its 45.9 mm flat port, with what a real one
// also has: a principal point off centre and a little barrel distortion.
CameraModel flatPortCamera() {
  auto camera = loadCameraModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/camera-696x520.json");
  if (!camera) qFatal("%s", camera.error().c_str());
  CameraModel model = camera.value();
  model.p0_px = 351.0;
  model.q0_px = 257.5;
  model.distortion = BrownDistortion{{-0.02, 0.0, 0.0, 0.0, 0.0}};
  return model;
}

UuvModel shippedUuv() {
  auto uuv = loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/iver2-5led.json");
  if (!uuv) qFatal("%s", uuv.error().c_str());
  return uuv.value();
}

CheckerboardPattern pattern25mm() {
  CheckerboardPattern pattern;
  pattern.square_m = 0.025;
  return pattern;
}

std::vector<CheckerboardView> exactViews(const CameraModel& camera, const CheckerboardPattern& pattern,
                                         std::size_t count) {
  CheckerboardRenderer renderer(camera, pattern);
  std::vector<CheckerboardView> views;
  auto poses = checkerboardPoses(camera, pattern, count, 21);
  if (!poses) qFatal("%s", poses.error().c_str());
  for (std::size_t k = 0; k < count; ++k) {
    CheckerboardView view{"view " + std::to_string(k), {}};
    for (const auto& pixel : renderer.cornerPixels(poses.value()[k])) view.corners_px.push_back(*pixel);
    views.push_back(std::move(view));
  }
  return views;
}

double parameter(const CameraFit& fit, const char* name) {
  const ParameterEstimate* p = fit.parameter(name);
  if (!p) qFatal("no parameter %s", name);
  return p->value;
}

double sigma(const CameraFit& fit, const char* name) { return fit.parameter(name)->sigma; }

}  // namespace

class TestCheckerboardCalibration final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void exactCornersGiveTheCameraBack() {
    const CameraModel truth = flatPortCamera();
    const CheckerboardPattern pattern = pattern25mm();
    auto fit = calibrateCheckerboard(exactViews(truth, pattern, 12), pattern, truth.width_px, truth.height_px, {});
    QVERIFY2(fit.isOk(), fit.error().c_str());
    const CameraFit& refractive = *fit->refractive;
    QVERIFY(refractive.residuals.rms_px < 1e-3);
    QVERIFY(std::abs(parameter(refractive, "focal_px") / truth.fx_px - 1.0) < 1e-5);
    QVERIFY(std::abs(parameter(refractive, "p0_px") - truth.p0_px) < 0.01);
    QVERIFY(std::abs(parameter(refractive, "q0_px") - truth.q0_px) < 0.01);
    QVERIFY(std::abs(parameter(refractive, "k1") - truth.distortion->k[0]) < 1e-4);
    QVERIFY(std::abs(parameter(refractive, "port_distance_m") - truth.refraction->port_distance_m) < 1e-5);
    QCOMPARE(parameter(refractive, "water_index"), 1.33);
    QVERIFY(refractive.parameter("water_index")->fixed);
    QVERIFY(&fit->chosen() == &*fit->refractive);
  }

  // The case end to end: frames rendered through the port, corners found by OpenCV,
  // both fits.
  void renderedFlatPortCameraIsRecovered() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const CameraModel truth = flatPortCamera();
    CheckerboardRunOptions run;
    run.pattern = pattern25mm();
    run.out_directory = dir.filePath("board").toStdString();
    run.frames = 24;
    run.seed = 7;
    QElapsedTimer timer;
    timer.start();
    auto written = runCheckerboardSimulation(run, truth, shippedUuv());
    QVERIFY2(written.isOk(), written.error().c_str());
    const qint64 render_ms = timer.restart();
    auto frames = findCheckerboards(run.out_directory, run.pattern);
    QVERIFY2(frames.isOk(), frames.error().c_str());
    const qint64 find_ms = timer.restart();
    QVERIFY(frames->camera.has_value());
    QCOMPARE(frames->frames_read, std::size_t{24});
    QVERIFY2(frames->views.size() >= 22, qPrintable(QString::number(frames->views.size())));
    auto fit = calibrateCheckerboard(frames->views, run.pattern, frames->width_px, frames->height_px, {});
    QVERIFY2(fit.isOk(), fit.error().c_str());
    const qint64 fit_ms = timer.elapsed();
    const CameraFit& pinhole = fit->pinhole;
    const CameraFit& refractive = *fit->refractive;

    const double focal_error = parameter(refractive, "focal_px") / truth.fx_px - 1.0;
    const double pinhole_focal_error = parameter(pinhole, "focal_px") / truth.fx_px - 1.0;
    const double port_m = parameter(refractive, "port_distance_m");
    const double port_error = port_m / truth.refraction->port_distance_m - 1.0;
    qInfo("%zu views; render %lld ms, corners %lld ms, fits %lld ms", frames->views.size(), render_ms, find_ms, fit_ms);
    qInfo("refractive: focal %+.3f %% (+- %.3f px), port distance %.2f mm (%+.2f %%, +- %.2f mm), principal point "
          "%+.3f %+.3f px, k1 %.4f", 100.0 * focal_error, sigma(refractive, "focal_px"), 1e3 * port_m,
          100.0 * port_error, 1e3 * sigma(refractive, "port_distance_m"), parameter(refractive, "p0_px") - truth.p0_px,
          parameter(refractive, "q0_px") - truth.q0_px, parameter(refractive, "k1"));
    qInfo("pinhole: focal %+.3f %%", 100.0 * pinhole_focal_error);
    for (const auto* f : {&pinhole, &refractive})
      qInfo("%s corners: rms %.3f px, edge rms %.3f px (%zu corners), edge max %.3f px",
            f == &pinhole ? "pinhole" : "refractive", f->residuals.rms_px, f->residuals.edge_rms_px,
            f->residuals.edge_points, f->residuals.edge_max_px);

    // The focal length within 0.5 % (it comes out far better), the principal point and the
    // lens distortion close.
    QVERIFY2(std::abs(focal_error) < 0.005, qPrintable(QString::number(focal_error)));
    QVERIFY(std::abs(parameter(refractive, "p0_px") - truth.p0_px) < 0.5);
    QVERIFY(std::abs(parameter(refractive, "q0_px") - truth.q0_px) < 0.5);
    // The port distance shows only through the port's parallax, a few hundredths of a pixel at
    // arm's length: it is found within its stated uncertainty, and that is a few millimetres.
    const double port_sigma = sigma(refractive, "port_distance_m");
    QVERIFY2(std::abs(port_m - truth.refraction->port_distance_m) < 3.0 * port_sigma,
             qPrintable(QString("%1 +- %2").arg(port_m).arg(port_sigma)));
    QVERIFY2(port_sigma < 0.006, qPrintable(QString::number(port_sigma)));
    QVERIFY(std::abs(port_error) < 0.15);
    // Both fit the corners to the finder's accuracy: the corners alone do not show the port.
    QVERIFY(refractive.residuals.rms_px < 0.1);
    QVERIFY(pinhole.residuals.rms_px < 0.15);

    // Where they differ: imaging the docking ranges at the edge of the field. The refractive
    // camera agrees with the true one to a fraction of a pixel; the pinhole, whose single
    // centre sits behind the lens, misplaces the edge by pixels at the docking arm's 2 m.
    for (double range_m : {2.0, 5.0, 10.0}) {
      const auto right = edgeDisagreement(truth, refractive.camera, range_m);
      const auto wrong = edgeDisagreement(truth, pinhole.camera, range_m);
      qInfo("edge of the field at %4.1f m: refractive rms %.3f px (max %.3f), pinhole rms %.3f px (max %.3f)", range_m,
            right.rms_px, right.max_px, wrong.rms_px, wrong.max_px);
      QVERIFY(right.pixels > 1000);
      QVERIFY2(right.rms_px < 0.3, qPrintable(QString::number(right.rms_px)));
      QVERIFY2(wrong.rms_px > 3.0 * right.rms_px, qPrintable(QString("%1 %2").arg(wrong.rms_px).arg(right.rms_px)));
      if (range_m == 2.0) QVERIFY2(wrong.rms_px >= 1.0, qPrintable(QString::number(wrong.rms_px)));
    }
  }

  void pinholeModelWritesThePinholeFit() {
    const CameraModel truth = flatPortCamera();
    CheckerboardCalibrationOptions options;
    options.model = CalibrationModel::Pinhole;
    auto fit = calibrateCheckerboard(exactViews(truth, pattern25mm(), 8), pattern25mm(), truth.width_px,
                                     truth.height_px, options);
    QVERIFY2(fit.isOk(), fit.error().c_str());
    QVERIFY(!fit->refractive);
    QVERIFY(&fit->chosen() == &fit->pinhole);
    QVERIFY(!fit->chosen().camera.refraction);
    QVERIFY(fit->chosen().camera.distortion);
  }

  void separateFocalLengths() {
    const CameraModel truth = flatPortCamera();
    CheckerboardCalibrationOptions options;
    options.equal_focal = false;
    auto fit = calibrateCheckerboard(exactViews(truth, pattern25mm(), 10), pattern25mm(), truth.width_px,
                                     truth.height_px, options);
    QVERIFY2(fit.isOk(), fit.error().c_str());
    QVERIFY(fit->refractive->parameter("fx_px") && fit->refractive->parameter("fy_px"));
    QVERIFY(!fit->refractive->parameter("focal_px"));
    QVERIFY(std::abs(parameter(*fit->refractive, "fy_px") / truth.fy_px - 1.0) < 1e-4);
  }

  void badInputIsRefused_data() {
    QTest::addColumn<int>("views");
    QTest::addColumn<int>("drop_corners");
    QTest::addColumn<double>("water_index");
    QTest::addColumn<double>("shift_px");
    QTest::addColumn<QString>("message");
    QTest::newRow("too few views") << 3 << 0 << 1.33 << 0.0 << QString("at least 4");
    QTest::newRow("no views") << 0 << 0 << 1.33 << 0.0 << QString("found in 0 views");
    QTest::newRow("wrong corner count") << 6 << 1 << 1.33 << 0.0 << QString("pattern has 54");
    QTest::newRow("water index") << 6 << 0 << 2.5 << 0.0 << QString("water index");
    QTest::newRow("corner outside") << 6 << 0 << 1.33 << 2000.0 << QString("outside");
  }
  void badInputIsRefused() {
    QFETCH(int, views);
    QFETCH(int, drop_corners);
    QFETCH(double, water_index);
    QFETCH(double, shift_px);
    QFETCH(QString, message);
    const CameraModel truth = flatPortCamera();
    std::vector<CheckerboardView> list = views > 0 ? exactViews(truth, pattern25mm(), static_cast<std::size_t>(views))
                                                   : std::vector<CheckerboardView>{};
    if (!list.empty()) {
      for (int i = 0; i < drop_corners; ++i) list.back().corners_px.pop_back();
      list.back().corners_px.front().x() += shift_px;
    }
    CheckerboardCalibrationOptions options;
    options.water_index = water_index;
    auto fit = calibrateCheckerboard(list, pattern25mm(), truth.width_px, truth.height_px, options);
    QVERIFY(!fit.isOk());
    QVERIFY2(fit.error().find(message.toStdString()) != std::string::npos, fit.error().c_str());
  }

  void folderOfStillsIsRead() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const CameraModel truth = flatPortCamera();
    CheckerboardRenderer renderer(truth, pattern25mm());
    auto poses = checkerboardPoses(truth, pattern25mm(), 3, 4);
    QVERIFY(poses.isOk());
    for (std::size_t k = 0; k < 3; ++k) {
      CheckerboardRenderRequest request;
      request.board_pose = poses.value()[k];
      request.exposure_us = renderer.autoExposure_us(request);
      auto frame = renderer.render(request);
      QVERIFY(frame.isOk());
      QVERIFY(cv::imwrite(dir.filePath(QString("still-%1.png").arg(k)).toStdString(), frame->image));
    }
    auto frames = findCheckerboards(dir.path().toStdString(), pattern25mm());
    QVERIFY2(frames.isOk(), frames.error().c_str());
    QCOMPARE(frames->frames_read, std::size_t{3});
    QCOMPARE(frames->views.size(), std::size_t{3});
    QCOMPARE(frames->views.front().name, std::string("still-0.png"));
    QCOMPARE(frames->width_px, truth.width_px);
    QVERIFY(!frames->camera);

    // Another pattern is not found in them.
    CheckerboardPattern other = pattern25mm();
    other.columns = 7;
    other.rows = 5;
    auto none = findCheckerboards(dir.path().toStdString(), other);
    QVERIFY2(none.isOk(), none.error().c_str());
    QVERIFY(none->views.empty());
    QCOMPARE(none->without_board.size(), std::size_t{3});

    QTemporaryDir empty;
    auto nothing = findCheckerboards(empty.path().toStdString(), pattern25mm());
    QVERIFY(!nothing.isOk());
    QVERIFY2(nothing.error().find("neither a sequence") != std::string::npos, nothing.error().c_str());
  }
};

QTEST_GUILESS_MAIN(TestCheckerboardCalibration)
#include "tst_checkerboard_calibration.moc"
