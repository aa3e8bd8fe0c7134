// project() and unproject() agree, with and without distortion and flat-port refraction, and
// the refraction model behaves as ALGORITHMS section 9 describes.
#include <QtTest>

#include <cmath>

#include "docksight/camera_model.hpp"
#include "docksight/units.hpp"

using docksight::core::BrownDistortion;
using docksight::core::CameraModel;
using docksight::core::FlatPortRefraction;

namespace {

CameraModel reportCamera() { return CameraModel(696, 520, 348.0, 260.0, 956.0, 956.0); }

}  // namespace

class TestCameraModel final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void pinholeMatchesReportEquations_data();
  void pinholeMatchesReportEquations();
  void roundTrip_data();
  void roundTrip();
  void refractionIsParaxialNearAxis();
  void refractionErrorAtFieldEdgeIsAFewPercent();
  void pointsBehindCameraDoNotProject();
  void nonFinitePixelsDoNotUnproject();
  void validateRejectsBadModels();
  void fieldOfViewOfReportCamera();
  void tiltedPortRoundTrip_data();
  void tiltedPortRoundTrip();
  void zeroTiltIsTheSquarePort();
  void tiltedPortMovesTheImage();
};

void TestCameraModel::pinholeMatchesReportEquations_data() {
  QTest::addColumn<double>("xi");
  QTest::addColumn<double>("mu");
  QTest::addColumn<double>("nu");
  QTest::newRow("centre") << 5.0 << 0.0 << 0.0;
  QTest::newRow("right") << 5.0 << 0.5 << 0.0;
  QTest::newRow("down-left") << 11.0 << -1.2 << 0.9;
}

void TestCameraModel::pinholeMatchesReportEquations() {
  QFETCH(double, xi);
  QFETCH(double, mu);
  QFETCH(double, nu);
  const CameraModel camera = reportCamera();
  const auto pixel = camera.project({xi, mu, nu});
  QVERIFY(pixel);
  // P = (p - p0) / C = mu / xi, Q = (q - q0) / C = nu / xi.
  QVERIFY(std::abs((pixel->x() - 348.0) / 956.0 - mu / xi) < 1e-14);
  QVERIFY(std::abs((pixel->y() - 260.0) / 956.0 - nu / xi) < 1e-14);
  const auto pq = camera.normalised(*pixel);
  QVERIFY(pq);
  QVERIFY(std::abs(pq->x() - mu / xi) < 1e-12);
  QVERIFY(std::abs(pq->y() - nu / xi) < 1e-12);
}

void TestCameraModel::roundTrip_data() {
  QTest::addColumn<bool>("distorted");
  QTest::addColumn<bool>("refracted");
  QTest::addColumn<double>("port_distance_m");
  QTest::newRow("pinhole") << false << false << 0.0;
  QTest::newRow("distortion") << true << false << 0.0;
  QTest::newRow("refraction at port 0") << false << true << 0.0;
  QTest::newRow("refraction, report port") << false << true << 0.0459;
  QTest::newRow("both") << true << true << 0.0459;
}

void TestCameraModel::roundTrip() {
  QFETCH(bool, distorted);
  QFETCH(bool, refracted);
  QFETCH(double, port_distance_m);
  CameraModel camera = reportCamera();
  if (distorted) camera.distortion = BrownDistortion{{-0.12, 0.05, 0.001, -0.0008, 0.0}};
  if (refracted) camera.refraction = FlatPortRefraction{1.33, port_distance_m};
  for (double p = 0.0; p <= 695.0; p += 115.8) {
    for (double q = 0.0; q <= 519.0; q += 103.8) {
      const auto ray = camera.unproject({p, q});
      QVERIFY(ray);
      QVERIFY(std::abs(ray->direction.norm() - 1.0) < 1e-12);
      for (double distance_m : {1.5, 6.0, 14.0}) {
        const Eigen::Vector3d point = ray->origin_m + distance_m * ray->direction;
        const auto back = camera.project(point);
        QVERIFY(back);
        QVERIFY2((*back - Eigen::Vector2d(p, q)).norm() < 1e-6,
                 qPrintable(QString("pixel (%1, %2) came back as (%3, %4)").arg(p).arg(q).arg(back->x()).arg(back->y())));
      }
    }
  }
}

void TestCameraModel::refractionIsParaxialNearAxis() {
  CameraModel pinhole = reportCamera();
  CameraModel port = reportCamera();
  port.refraction = FlatPortRefraction{1.33, 0.0};
  const Eigen::Vector3d near_axis(10.0, 0.01, -0.01);
  const auto a = pinhole.project(near_axis);
  const auto b = port.project(near_axis);
  QVERIFY(a && b);
  QVERIFY((*a - *b).norm() < 1e-3);
}

void TestCameraModel::refractionErrorAtFieldEdgeIsAFewPercent() {
  // Near the edge of the field the paraxial model's angle error is a few percent (the report
  // quotes up to 6 % at the edge of a 55 deg in-air field).
  CameraModel pinhole = reportCamera();
  CameraModel port = reportCamera();
  port.refraction = FlatPortRefraction{1.33, 0.0};
  const double angle_rad = docksight::core::degToRad(19.0);
  const Eigen::Vector3d edge(10.0, 10.0 * std::tan(angle_rad), 0.0);
  const auto a = pinhole.project(edge);
  const auto b = port.project(edge);
  QVERIFY(a && b);
  const double relative = std::abs((b->x() - 348.0) - (a->x() - 348.0)) / std::abs(a->x() - 348.0);
  QVERIFY2(relative > 0.01 && relative < 0.08, qPrintable(QString::number(relative)));
}

void TestCameraModel::pointsBehindCameraDoNotProject() {
  CameraModel camera = reportCamera();
  QVERIFY(!camera.project({-1.0, 0.0, 0.0}));
  QVERIFY(!camera.project({0.0, 1.0, 0.0}));
  camera.refraction = FlatPortRefraction{1.33, 0.0459};
  QVERIFY(!camera.project({0.03, 0.0, 0.0}));  // between the lens and the port
  camera.refraction = FlatPortRefraction{1.33, 0.0};
  QVERIFY(!camera.project({1.0, 5.0, 0.0}));   // beyond the critical angle
  QVERIFY(!camera.project({std::nan(""), 0.0, 0.0}));
}

void TestCameraModel::nonFinitePixelsDoNotUnproject() {
  const CameraModel camera = reportCamera();
  QVERIFY(!camera.unproject({std::nan(""), 1.0}));
  QVERIFY(!camera.normalised({1.0, std::numeric_limits<double>::infinity()}));
}

void TestCameraModel::validateRejectsBadModels() {
  CameraModel camera = reportCamera();
  QVERIFY(!camera.validate());
  camera.fx_px = 0.0;
  QVERIFY(camera.validate());
  camera = reportCamera();
  camera.width_px = 1;
  QVERIFY(camera.validate());
  camera = reportCamera();
  camera.refraction = FlatPortRefraction{0.5, 0.0};
  QVERIFY(camera.validate());
}

void TestCameraModel::fieldOfViewOfReportCamera() {
  // 696 px across at C = 956 px is about 40 deg in water (ALGORITHMS section 10).
  const double fov_deg = docksight::core::radToDeg(reportCamera().horizontalFov_rad());
  QVERIFY2(std::abs(fov_deg - 40.0) < 1.0, qPrintable(QString::number(fov_deg)));
}

void TestCameraModel::tiltedPortRoundTrip_data() {
  QTest::addColumn<double>("tilt_mu_deg");
  QTest::addColumn<double>("tilt_nu_deg");
  QTest::addColumn<bool>("distorted");
  QTest::newRow("towards mu") << 1.0 << 0.0 << false;
  QTest::newRow("towards -nu") << 0.0 << -2.0 << false;
  QTest::newRow("both, distorted") << 0.7 << 0.4 << true;
  QTest::newRow("strong") << 10.0 << -6.0 << false;
}

void TestCameraModel::tiltedPortRoundTrip() {
  // Every pixel's ray goes back to the same pixel, and every camera point's pixel has a ray
  // that passes through the point.
  QFETCH(double, tilt_mu_deg);
  QFETCH(double, tilt_nu_deg);
  QFETCH(bool, distorted);
  CameraModel camera = reportCamera();
  if (distorted) camera.distortion = BrownDistortion{{-0.12, 0.05, 0.001, -0.0008, 0.0}};
  FlatPortRefraction port{1.33, 0.0459};
  port.tilt_mu_rad = docksight::core::degToRad(tilt_mu_deg);
  port.tilt_nu_rad = docksight::core::degToRad(tilt_nu_deg);
  camera.refraction = port;
  QVERIFY(!camera.validate());
  for (double p = 0.0; p <= 695.0; p += 115.8) {
    for (double q = 0.0; q <= 519.0; q += 103.8) {
      const auto ray = camera.unproject({p, q});
      QVERIFY(ray);
      QVERIFY(std::abs(ray->direction.norm() - 1.0) < 1e-12);
      for (double distance_m : {1.5, 6.0, 14.0}) {
        const Eigen::Vector3d point = ray->origin_m + distance_m * ray->direction;
        const auto back = camera.project(point);
        QVERIFY(back);
        QVERIFY2((*back - Eigen::Vector2d(p, q)).norm() < 1e-6,
                 qPrintable(QString("pixel (%1, %2) came back as (%3, %4)").arg(p).arg(q).arg(back->x()).arg(back->y())));
      }
    }
  }
  for (const Eigen::Vector3d& point : {Eigen::Vector3d(2.0, 0.3, -0.2), Eigen::Vector3d(13.0, -4.0, 1.5)}) {
    const auto pixel = camera.project(point);
    QVERIFY(pixel);
    const auto ray = camera.unproject(*pixel);
    QVERIFY(ray);
    const Eigen::Vector3d to_point = point - ray->origin_m;
    QVERIFY((to_point - to_point.dot(ray->direction) * ray->direction).norm() < 1e-8);
  }
}

void TestCameraModel::zeroTiltIsTheSquarePort() {
  // A zero tilt is today's model exactly; a vanishing one (traced in 3-D) agrees with it.
  CameraModel square = reportCamera();
  square.refraction = FlatPortRefraction{1.33, 0.0459};
  CameraModel zero = square;
  zero.refraction->tilt_mu_rad = 0.0;
  zero.refraction->tilt_nu_rad = 0.0;
  CameraModel tiny = square;
  tiny.refraction->tilt_mu_rad = 1e-12;
  for (const Eigen::Vector3d& point : {Eigen::Vector3d(5.0, 0.0, 0.0), Eigen::Vector3d(2.0, 0.6, -0.4),
                                      Eigen::Vector3d(13.0, -4.5, 2.0)}) {
    const auto a = square.project(point);
    const auto b = zero.project(point);
    const auto c = tiny.project(point);
    QVERIFY(a && b && c);
    QCOMPARE(b->x(), a->x());
    QCOMPARE(b->y(), a->y());
    QVERIFY2((*c - *a).norm() < 1e-7, qPrintable(QString::number((*c - *a).norm())));
    const auto ray_a = square.unproject(*a);
    const auto ray_c = tiny.unproject(*a);
    QVERIFY(ray_a && ray_c);
    QVERIFY((ray_a->direction - ray_c->direction).norm() < 1e-9);
    QVERIFY((ray_a->origin_m - ray_c->origin_m).norm() < 1e-9);
  }
}

void TestCameraModel::tiltedPortMovesTheImage() {
  // A port leaning towards +mu bends every ray a little: a point on the axis no longer images
  // at the principal point, and the shift grows with the tilt.
  CameraModel camera = reportCamera();
  camera.refraction = FlatPortRefraction{1.33, 0.0459};
  const Eigen::Vector3d on_axis(8.0, 0.0, 0.0);
  double previous_shift_px = 0.0;
  for (double tilt_deg : {0.5, 1.0, 2.0}) {
    camera.refraction->tilt_mu_rad = docksight::core::degToRad(tilt_deg);
    const auto pixel = camera.project(on_axis);
    QVERIFY(pixel);
    const double shift_px = std::abs(pixel->x() - 348.0);
    QVERIFY2(shift_px > previous_shift_px, qPrintable(QString::number(shift_px)));
    QVERIFY(std::abs(pixel->y() - 260.0) < 1e-9);
    previous_shift_px = shift_px;
  }
  camera.refraction->tilt_mu_rad = docksight::core::degToRad(31.0);
  QVERIFY(camera.validate());  // beyond any mounting
}

QTEST_GUILESS_MAIN(TestCameraModel)
#include "tst_camera_model.moc"
