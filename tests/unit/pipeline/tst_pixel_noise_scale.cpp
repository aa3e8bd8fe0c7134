// The pixel noise the tracking flow learns from its poses' residuals (pixel_noise_scale.hpp):
// the normalised residual sum, the pooled variance factor over a window of frames, and that
// fitted poses of noisy LEDs give back the noise they were made with.
#include <QtTest>

#include <random>

#include "../pose/pose_test_support.hpp"
#include "docksight/interfaces/pose_solver.hpp"
#include "docksight/pipeline/pixel_noise_scale.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/pose_refinement.hpp"

using docksight::core::Correspondence;
using docksight::core::PixelNoiseScale;
using docksight::core::normalisedResidualSquares;

class TestPixelNoiseScale final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void residualSquaresAreNormalisedBySigma() {
    const auto camera = docksight::test::pinholeCamera();
    const auto uuv = docksight::test::fiveLedUuv();
    const auto pose = docksight::test::makePose(8.0, 2.0, -1.0, 0.0, 0.0, 180.0);
    auto correspondences = docksight::test::project(camera, uuv, pose, docksight::test::firstLeds(5), 0.5);
    QCOMPARE(correspondences.size(), std::size_t{5});
    const auto exact = normalisedResidualSquares(camera, uuv, correspondences, pose);
    QVERIFY(exact.has_value());
    QVERIFY(*exact < 1e-12);
    // Every LED 0.5 px off (0.3, 0.4) at sigma 0.5: one unit each.
    for (Correspondence& c : correspondences) c.pixel += Eigen::Vector2d(0.3, 0.4);
    const auto shifted = normalisedResidualSquares(camera, uuv, correspondences, pose);
    QVERIFY(shifted.has_value());
    QVERIFY(std::abs(*shifted - 5.0) < 1e-9);
  }

  void unknownLedOrZeroSigmaGivesNothing_data() {
    QTest::addColumn<std::size_t>("led_index");
    QTest::addColumn<double>("sigma_px");
    QTest::newRow("no such LED") << std::size_t{9} << 1.0;
    QTest::newRow("zero sigma") << std::size_t{0} << 0.0;
  }

  void unknownLedOrZeroSigmaGivesNothing() {
    QFETCH(std::size_t, led_index);
    QFETCH(double, sigma_px);
    const auto camera = docksight::test::pinholeCamera();
    const auto uuv = docksight::test::fiveLedUuv();
    const auto pose = docksight::test::makePose(8.0, 0.0, 0.0, 0.0, 0.0, 180.0);
    auto correspondences = docksight::test::project(camera, uuv, pose, docksight::test::firstLeds(5));
    correspondences[0].led_index = led_index;
    correspondences[0].sigma_px = sigma_px;
    QVERIFY(!normalisedResidualSquares(camera, uuv, correspondences, pose).has_value());
  }

  void factorIsOneUntilEnoughDegreesOfFreedom() {
    PixelNoiseScale scale;
    scale.configure(10, 12);
    QCOMPARE(scale.varianceFactor(), 1.0);
    scale.add(16.0, 4);
    scale.add(16.0, 4);
    QCOMPARE(scale.varianceFactor(), 1.0);  // 8 of the 12 needed
    scale.add(16.0, 4);
    QCOMPARE(scale.varianceFactor(), 4.0);
  }

  void windowForgetsOldFrames() {
    PixelNoiseScale scale;
    scale.configure(5, 4);
    for (int i = 0; i < 5; ++i) scale.add(40.0, 4);  // ten times the guessed variance
    QCOMPARE(scale.varianceFactor(), 10.0);
    for (int i = 0; i < 4; ++i) scale.add(4.0, 4);    // the guess was right after all
    QCOMPARE(scale.varianceFactor(), (40.0 + 4 * 4.0) / 20.0);
    scale.add(4.0, 4);
    QCOMPARE(scale.varianceFactor(), 1.0);
    // A shorter window drops the oldest at once.
    scale.add(40.0, 4);
    scale.configure(1, 4);
    QCOMPARE(scale.varianceFactor(), 10.0);
  }

  void offResetAndBounds() {
    PixelNoiseScale scale;
    scale.configure(0, 1);
    scale.add(100.0, 4);
    QCOMPARE(scale.varianceFactor(), 1.0);  // window 0: off
    scale.configure(10, 1);
    scale.add(0.0, 4);
    QCOMPARE(scale.varianceFactor(), PixelNoiseScale::kMinFactor);
    scale.add(1e9, 4);
    QCOMPARE(scale.varianceFactor(), PixelNoiseScale::kMaxFactor);
    scale.reset();
    QCOMPARE(scale.varianceFactor(), 1.0);
    scale.add(std::numeric_limits<double>::quiet_NaN(), 4);  // ignored, not poisoning the sums
    scale.add(8.0, 4);
    QCOMPARE(scale.varianceFactor(), 2.0);
  }

  // Poses fitted to LEDs with pixel noise sigma_true, guessed as 1 px: the factor is
  // sigma_true^2 to within its statistical scatter (sd sqrt(2 / dof), 6 % for 600 dof).
  void fittedPosesGiveBackTheirNoise_data() {
    QTest::addColumn<double>("sigma_true_px");
    QTest::addColumn<double>("range_m");
    QTest::newRow("0.05 px at 6 m") << 0.05 << 6.0;
    QTest::newRow("0.3 px at 12 m") << 0.3 << 12.0;
    QTest::newRow("2 px at 9 m") << 2.0 << 9.0;
  }

  void fittedPosesGiveBackTheirNoise() {
    QFETCH(double, sigma_true_px);
    QFETCH(double, range_m);
    const auto camera = docksight::test::flatPortCamera();
    const auto uuv = docksight::test::fiveLedUuv();
    std::mt19937_64 rng(7);
    PixelNoiseScale scale;
    constexpr std::size_t kFrames = 150;
    scale.configure(kFrames, 20);
    for (std::size_t frame = 0; frame < kFrames; ++frame) {
      const auto truth = docksight::test::makePose(range_m, 0.1 * static_cast<double>(frame % 20), -2.0, 3.0, 1.0, 175.0);
      auto correspondences =
          docksight::test::project(camera, uuv, truth, docksight::test::firstLeds(5), sigma_true_px, &rng);
      QCOMPARE(correspondences.size(), std::size_t{5});
      for (Correspondence& c : correspondences) c.sigma_px = 1.0;  // the guess
      docksight::core::SolverInput input;
      input.camera = &camera;
      input.uuv = &uuv;
      input.correspondences = correspondences;
      auto observations = docksight::core::preparePoseObservations(input);
      QVERIFY(observations);
      const auto fitted = docksight::core::refinePose(camera, observations.value(), truth);
      QVERIFY(fitted.converged);
      const auto squares = normalisedResidualSquares(camera, uuv, correspondences, fitted.pose);
      QVERIFY(squares.has_value());
      scale.add(*squares, 2 * 5 - 6);
    }
    const double expected = sigma_true_px * sigma_true_px;
    QVERIFY2(std::abs(scale.varianceFactor() / expected - 1.0) < 0.25,
             qPrintable(QString("factor %1, expected %2").arg(scale.varianceFactor()).arg(expected)));
  }
};

QTEST_GUILESS_MAIN(TestPixelNoiseScale)
#include "tst_pixel_noise_scale.moc"
