// The "kalman" pose filter (plugins/filters/kalman) on simulated solver poses: smoothing of a
// constant-velocity approach, yaw through +-180 deg, rejection of a jump and re-joining of a
// real move, coasting through a dropout, chi-square consistency of its innovations, reset.
#include <QtTest>

#include <algorithm>
#include <array>

#include "chi_square.hpp"
#include "filter_test_support.hpp"
#include "kalman_filter.hpp"
#include "so3.hpp"

using namespace docksight;
using docksight::plugins::kalman::KalmanPoseFilter;

namespace {

// The error components (xi, mu, nu in m; roll, pitch, yaw in deg; yaw wrapped).
std::array<double, 6> componentErrors(const core::Pose& estimate, const core::Pose& truth) {
  const Eigen::Vector3d d = estimate.position_m - truth.position_m;
  return {d.x(), d.y(), d.z(), core::radToDeg(core::wrapAngle(estimate.roll_rad - truth.roll_rad)),
          core::radToDeg(core::wrapAngle(estimate.pitch_rad - truth.pitch_rad)),
          core::radToDeg(core::wrapAngle(estimate.yaw_rad - truth.yaw_rad))};
}

std::array<double, 6> standardDeviations(const std::vector<std::array<double, 6>>& errors) {
  std::array<double, 6> sd{};
  for (std::size_t c = 0; c < 6; ++c) {
    double mean = 0.0;
    for (const auto& e : errors) mean += e[c];
    mean /= static_cast<double>(errors.size());
    double sum = 0.0;
    for (const auto& e : errors) sum += (e[c] - mean) * (e[c] - mean);
    sd[c] = std::sqrt(sum / static_cast<double>(errors.size() - 1));
  }
  return sd;
}

std::unique_ptr<KalmanPoseFilter> makeFilter(const core::ParameterSet& parameters = {}) {
  auto filter = std::make_unique<KalmanPoseFilter>();
  const auto status = filter->setParameters(parameters);
  if (!status) qWarning("%s", status.message().c_str());
  return status ? std::move(filter) : nullptr;
}

// A truth that moves as the filter's own model says: white acceleration of the filter's
// default densities, in position and in rotation.
class ModelTruth final {
 public:
  ModelTruth(double acceleration_mps2, double angular_acceleration_dps2, std::uint64_t seed)
      : q_a_(acceleration_mps2 * acceleration_mps2),
        q_w_(core::degToRad(angular_acceleration_dps2) * core::degToRad(angular_acceleration_dps2)),
        rng_(seed) {
    core::Pose start;
    start.position_m = {9.0, 0.3, -0.2};
    start.roll_rad = core::degToRad(5.4);
    start.yaw_rad = core::degToRad(178.0);
    position_ = start.position_m;
    orientation_ = start.quaternion();
    velocity_ = {-0.35, 0.02, 0.0};
  }

  core::Pose pose() const { return core::Pose::fromQuaternion(orientation_, position_); }

  void step(double dt) {
    position_ += velocity_ * dt;
    orientation_ = (plugins::kalman::expMap(angular_velocity_ * dt) * orientation_).normalized();
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector2d p = whiteAcceleration(q_a_, dt);
      position_[axis] += p(0);
      velocity_[axis] += p(1);
    }
    Eigen::Vector3d turn, spin;
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector2d w = whiteAcceleration(q_w_, dt);
      turn[axis] = w(0);
      spin[axis] = w(1);
    }
    orientation_ = (plugins::kalman::expMap(turn) * orientation_).normalized();
    angular_velocity_ += spin;
  }

 private:
  // A draw of (integral, rate) with covariance q [dt^3/3, dt^2/2; dt^2/2, dt].
  Eigen::Vector2d whiteAcceleration(double q, double dt) {
    Eigen::Matrix2d c;
    c << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
    const Eigen::Matrix2d l = (q * c).llt().matrixL();
    return l * Eigen::Vector2d(normal_(rng_), normal_(rng_));
  }

  double q_a_, q_w_;
  Eigen::Vector3d position_, velocity_, angular_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace

class TestKalmanFilter final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void parametersSetTheGate_data();
  void parametersSetTheGate();
  void badParametersAreRefused();
  void firstPoseStartsTheFilter();
  void smoothsConstantVelocityApproach_data();
  void smoothsConstantVelocityApproach();
  void yawThrough180DoesNotJump();
  void outlierIsRejectedAndCounted_data();
  void outlierIsRejectedAndCounted();
  void realMoveIsRejoined();
  void ambiguousPosesNeverStartTheFilter();
  void dropoutIsCoastedAndRejoined_data();
  void dropoutIsCoastedAndRejoined();
  void coastEndsAfterMaxCoast();
  void innovationsAreChiSquare_data();
  void innovationsAreChiSquare();
  void learnedPixelNoiseScalesTheMeasurement_data();
  void learnedPixelNoiseScalesTheMeasurement();
  void adaptiveNoiseRisesInAManoeuvre();
  void resetClearsEverything();
  void timeRunningBackStartsOver();
};

void TestKalmanFilter::parametersSetTheGate_data() {
  QTest::addColumn<double>("probability");
  QTest::addColumn<double>("threshold");
  // chi-square(6) quantiles from the standard tables.
  QTest::newRow("0.95 (default)") << 0.95 << 12.5916;
  QTest::newRow("0.99") << 0.99 << 16.8119;
  QTest::newRow("0.999") << 0.999 << 22.4577;
}

void TestKalmanFilter::parametersSetTheGate() {
  QFETCH(double, probability);
  QFETCH(double, threshold);
  core::ParameterSet parameters;
  if (probability != 0.95) parameters.set("gate_probability", probability);
  auto filter = makeFilter(parameters);
  QVERIFY(filter);
  QVERIFY(std::abs(filter->gateThreshold() - threshold) < 1e-3);
}

void TestKalmanFilter::badParametersAreRefused() {
  QVERIFY(plugins::kalman::kalmanParameterBinder().status());
  KalmanPoseFilter filter;
  core::ParameterSet unknown;
  unknown.set("no_such_parameter", 1.0);
  QVERIFY(!filter.setParameters(unknown));
  core::ParameterSet out_of_range;
  out_of_range.set("gate_probability", 1.0);
  QVERIFY(!filter.setParameters(out_of_range));
  QCOMPARE(filter.settings().gate_probability, 0.95);  // a refused change leaves the settings
}

void TestKalmanFilter::firstPoseStartsTheFilter() {
  auto filter = makeFilter();
  QVERIFY(!filter->update(0, std::nullopt).valid);  // nothing seen yet
  test::MeasurementNoise noise;
  noise.correlation = 0.3;
  core::Pose pose = test::ConstantVelocityTrajectory{}.at(0.0);
  core::PoseSolution solution = test::exactMeasurement(pose);
  solution.covariance = noise.covariance();
  const core::PoseEstimate estimate = filter->update(test::frameTime_ns(1), solution);
  QVERIFY(estimate.valid);
  QVERIFY(test::positionError_m(estimate.pose, pose) < 1e-12);
  QVERIFY(test::attitudeError_deg(estimate.pose, pose) < 1e-9);
  // The covariance went to the rotation-error form and back: the solver's again.
  QVERIFY((estimate.covariance - *solution.covariance).cwiseAbs().maxCoeff() < 1e-12);
  QVERIFY(std::isnan(estimate.innovation_nis));  // nothing to compare the first pose with
  QVERIFY(!estimate.measurement_rejected);
}

void TestKalmanFilter::smoothsConstantVelocityApproach_data() {
  QTest::addColumn<double>("position_sigma_m");
  QTest::addColumn<double>("angle_sigma_deg");
  QTest::addColumn<bool>("with_covariance");
  QTest::newRow("5 cm, 1 deg, solver covariance") << 0.05 << 1.0 << true;
  QTest::newRow("20 cm, 3 deg, solver covariance") << 0.20 << 3.0 << true;
  // The fallback sigmas are the schema's defaults (0.1 m, 2 deg).
  QTest::newRow("10 cm, 2 deg, fallback sigmas") << 0.10 << 2.0 << false;
}

void TestKalmanFilter::smoothsConstantVelocityApproach() {
  QFETCH(double, position_sigma_m);
  QFETCH(double, angle_sigma_deg);
  QFETCH(bool, with_covariance);
  auto filter = makeFilter();
  test::ConstantVelocityTrajectory trajectory;
  trajectory.yaw_rate_dps = 1.0;
  test::NoisyMeasurer measurer({position_sigma_m, angle_sigma_deg, 0.0}, 1801);
  std::vector<std::array<double, 6>> raw, filtered;
  for (int frame = 0; frame < 200; ++frame) {
    const core::Pose truth = trajectory.at(0.1 * frame);
    const core::PoseSolution measured = measurer.measure(truth, with_covariance);
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), measured);
    QVERIFY(estimate.valid);
    if (frame < 20) continue;  // the velocity is learnt first
    raw.push_back(componentErrors(measured.pose, truth));
    filtered.push_back(componentErrors(estimate.pose, truth));
  }
  const auto raw_sd = standardDeviations(raw);
  const auto filtered_sd = standardDeviations(filtered);
  for (std::size_t c = 0; c < 6; ++c)
    QVERIFY2(filtered_sd[c] < 0.7 * raw_sd[c],
             qPrintable(QString("component %1: filtered sd %2, raw %3").arg(c).arg(filtered_sd[c]).arg(raw_sd[c])));
  QCOMPARE(filter->restartCount(), 0LL);
}

void TestKalmanFilter::yawThrough180DoesNotJump() {
  // Nose-on, turning at 4 deg/s: yaw runs 170 -> 180 = -180 -> -70 deg.
  auto filter = makeFilter();
  test::ConstantVelocityTrajectory trajectory;
  trajectory.yaw_deg = 170.0;
  trajectory.yaw_rate_dps = 4.0;
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 180);
  std::optional<core::Pose> previous;
  bool crossed = false;
  for (int frame = 0; frame < 300; ++frame) {
    const core::Pose truth = trajectory.at(0.1 * frame);
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), measurer.measure(truth));
    QVERIFY(estimate.valid);
    if (frame >= 20) {
      QVERIFY2(test::attitudeError_deg(estimate.pose, truth) < 2.5,
               qPrintable(QString("frame %1: attitude error %2 deg").arg(frame).arg(test::attitudeError_deg(estimate.pose, truth))));
    }
    if (previous) {
      // The truth turns 0.4 deg a frame; the output's yaw steps by about that, never by 360.
      const double step_deg = core::radToDeg(core::wrapAngle(estimate.pose.yaw_rad - previous->yaw_rad));
      QVERIFY2(std::abs(step_deg) < 2.0, qPrintable(QString("frame %1: yaw step %2 deg").arg(frame).arg(step_deg)));
      crossed = crossed || (previous->yaw_rad > 3.0 && estimate.pose.yaw_rad < -3.0);
    }
    previous = estimate.pose;
  }
  QVERIFY(crossed);
  // Only the gate's own false alarms (5 % of consistent poses, fewer here: the truth does not
  // accelerate), never a run of them at the crossing that would restart the filter.
  QVERIFY2(filter->rejectedCount() <= 15, qPrintable(QString("%1 rejected").arg(filter->rejectedCount())));
  QCOMPARE(filter->restartCount(), 0LL);
}

void TestKalmanFilter::outlierIsRejectedAndCounted_data() {
  QTest::addColumn<int>("axis");
  QTest::newRow("1 m along xi (range)") << 0;
  QTest::newRow("1 m along mu") << 1;
  QTest::newRow("1 m along nu") << 2;
}

void TestKalmanFilter::outlierIsRejectedAndCounted() {
  QFETCH(int, axis);
  auto filter = makeFilter();
  test::ConstantVelocityTrajectory trajectory;
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 77);
  constexpr int kOutlierFrame = 60;
  int flagged = 0;
  for (int frame = 0; frame < 100; ++frame) {
    const core::Pose truth = trajectory.at(0.1 * frame);
    core::PoseSolution measured = measurer.measure(truth);
    if (frame == kOutlierFrame) measured.pose.position_m[axis] += 1.0;
    const long long rejected_before = filter->rejectedCount();
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), measured);
    QVERIFY(estimate.valid);
    flagged += estimate.measurement_rejected;
    // The count and the flag agree on every frame.
    QCOMPARE(filter->rejectedCount() - rejected_before, estimate.measurement_rejected ? 1LL : 0LL);
    if (frame == kOutlierFrame) {
      QVERIFY(estimate.measurement_rejected);
      QVERIFY(estimate.innovation_nis > 100.0);  // (1 m / 5 cm)^2 = 400
      // It stays where it was, a filter's error (a few cm) from the truth, not 1 m.
      QVERIFY2(test::positionError_m(estimate.pose, truth) < 0.25, "the estimate followed the outlier");
    }
  }
  QCOMPARE(filter->rejectedCount(), static_cast<long long>(flagged));
  QVERIFY2(flagged <= 6, qPrintable(QString("%1 rejected").arg(flagged)));  // the outlier, and the gate's 5 % at most
  QCOMPARE(filter->restartCount(), 0LL);
}

void TestKalmanFilter::realMoveIsRejoined() {
  // From frame 60 on every pose is 1 m further: after max_consecutive_rejections rejections
  // the filter believes them.
  core::ParameterSet parameters;
  parameters.set("max_consecutive_rejections", std::int64_t{4});
  auto filter = makeFilter(parameters);
  test::ConstantVelocityTrajectory trajectory;
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 4);
  constexpr int kMoveFrame = 60;
  for (int frame = 0; frame < 100; ++frame) {
    core::Pose truth = trajectory.at(0.1 * frame);
    if (frame >= kMoveFrame) truth.position_m.x() += 1.0;
    const long long restarts_before = filter->restartCount();
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), measurer.measure(truth));
    if (frame >= kMoveFrame && frame < kMoveFrame + 4) {
      QVERIFY2(estimate.measurement_rejected, qPrintable(QString("frame %1 followed the jump").arg(frame)));
      QVERIFY(test::positionError_m(estimate.pose, truth) > 0.8);
    }
    if (frame == kMoveFrame + 4) {
      QVERIFY(!estimate.measurement_rejected);
      QCOMPARE(filter->restartCount(), restarts_before + 1);
    }
    if (frame >= kMoveFrame + 4) {
      QVERIFY2(test::positionError_m(estimate.pose, truth) < 0.25,
               qPrintable(QString("frame %1: %2 m from the moved target").arg(frame).arg(test::positionError_m(estimate.pose, truth))));
    }
  }
  QCOMPARE(filter->restartCount(), 1LL);
}

void TestKalmanFilter::ambiguousPosesNeverStartTheFilter() {
  core::ParameterSet parameters;
  parameters.set("max_consecutive_rejections", std::int64_t{2});
  auto filter = makeFilter(parameters);
  test::ConstantVelocityTrajectory trajectory;
  // The wrong one of two three-LED solutions, 6 m too far: it does not start the filter.
  core::Pose wrong = trajectory.at(0.0);
  wrong.position_m.x() += 6.0;
  core::PoseSolution ambiguous = test::exactMeasurement(wrong);
  ambiguous.ambiguous = true;
  QVERIFY(!filter->update(test::frameTime_ns(0), ambiguous).valid);
  // A sure pose does; ambiguous ones that agree with it update it.
  QVERIFY(filter->update(test::frameTime_ns(1), test::exactMeasurement(trajectory.at(0.1))).valid);
  core::PoseSolution agreeing = test::exactMeasurement(trajectory.at(0.2));
  agreeing.ambiguous = true;
  const core::PoseEstimate updated = filter->update(test::frameTime_ns(2), agreeing);
  QVERIFY(!updated.measurement_rejected);
  QVERIFY(std::isfinite(updated.innovation_nis));
  // A run of ambiguous jumps never restarts it, however long.
  for (int frame = 3; frame < 10; ++frame) {
    core::Pose far = trajectory.at(0.1 * frame);
    far.position_m.x() += 6.0;
    core::PoseSolution jump = test::exactMeasurement(far);
    jump.ambiguous = true;
    QVERIFY(filter->update(test::frameTime_ns(frame), jump).measurement_rejected);
  }
  QCOMPARE(filter->restartCount(), 0LL);
  QCOMPARE(filter->rejectedCount(), 7LL);
}

void TestKalmanFilter::dropoutIsCoastedAndRejoined_data() {
  QTest::addColumn<QString>("gap");
  QTest::newRow("no solution") << "none";
  QTest::newRow("invalid solution") << "invalid";
  QTest::newRow("homing only") << "homing";
}

void TestKalmanFilter::dropoutIsCoastedAndRejoined() {
  QFETCH(QString, gap);
  auto filter = makeFilter();
  test::ConstantVelocityTrajectory trajectory;
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 1000);
  constexpr int kGapStart = 100, kGapEnd = 110;  // 10 frames: 1 s without a pose
  std::optional<core::PoseEstimate> previous;
  double previous_trace = 0.0;
  for (int frame = 0; frame < 150; ++frame) {
    const core::Pose truth = trajectory.at(0.1 * frame);
    std::optional<core::PoseSolution> measured = measurer.measure(truth);
    const bool in_gap = frame >= kGapStart && frame < kGapEnd;
    if (in_gap) {
      if (gap == "none") {
        measured.reset();
      } else if (gap == "invalid") {
        measured->valid = false;
      } else {
        measured->valid = false;
        measured->homing_only = true;
      }
    }
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), measured);
    QVERIFY2(estimate.valid, qPrintable(QString("frame %1 not valid").arg(frame)));
    const double trace = estimate.covariance.topLeftCorner<3, 3>().trace();
    if (in_gap) {
      QVERIFY(std::isnan(estimate.innovation_nis));
      QVERIFY2(trace > previous_trace, "the covariance must grow while coasting");
      // The velocity carries the estimate along: 1 s at 0.4 m/s drifts 0.4 m if it did not.
      QVERIFY2(test::positionError_m(estimate.pose, truth) < 0.1,
               qPrintable(QString("frame %1: coasted %2 m off").arg(frame).arg(test::positionError_m(estimate.pose, truth))));
    }
    if (frame == kGapEnd) {
      QVERIFY(!estimate.measurement_rejected);
      // Re-joined without a jump: the grown covariance lets the first pose pull the estimate
      // by about its own noise (5 cm per axis), where a stale estimate would jump by the 0.4 m
      // the target travelled.
      QVERIFY2(test::positionError_m(estimate.pose, previous->pose) < 0.2, "the estimate jumped on re-joining");
      QVERIFY(trace < previous_trace);
    }
    if (frame >= kGapEnd) QVERIFY(test::positionError_m(estimate.pose, truth) < 0.15);
    previous = estimate;
    previous_trace = trace;
  }
  QCOMPARE(filter->restartCount(), 0LL);
}

void TestKalmanFilter::coastEndsAfterMaxCoast() {
  core::ParameterSet parameters;
  parameters.set("max_coast_s", 2.0);
  auto filter = makeFilter(parameters);
  test::ConstantVelocityTrajectory trajectory;
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 2);
  for (int frame = 0; frame <= 50; ++frame)
    QVERIFY(filter->update(test::frameTime_ns(frame), measurer.measure(trajectory.at(0.1 * frame))).valid);
  for (int frame = 51; frame <= 70; ++frame) QVERIFY(filter->update(test::frameTime_ns(frame), std::nullopt).valid);
  QVERIFY(!filter->update(test::frameTime_ns(71), std::nullopt).valid);  // 2.1 s after the last pose
  // The next pose starts the filter afresh, at that pose.
  const core::Pose truth = trajectory.at(8.0);
  const core::PoseEstimate restarted = filter->update(test::frameTime_ns(80), test::exactMeasurement(truth));
  QVERIFY(restarted.valid);
  QVERIFY(test::positionError_m(restarted.pose, truth) < 1e-12);
}

void TestKalmanFilter::innovationsAreChiSquare_data() {
  QTest::addColumn<double>("correlation");
  QTest::addColumn<std::uint64_t>("seed");
  QTest::newRow("independent components") << 0.0 << std::uint64_t{11};
  QTest::newRow("correlated components") << 0.4 << std::uint64_t{12};
}

void TestKalmanFilter::innovationsAreChiSquare() {
  QFETCH(double, correlation);
  QFETCH(std::uint64_t, seed);
  // A truth that moves as the model says and poses whose noise the covariance describes: the
  // NIS is chi-square(6), so the sum of N is chi-square(6 N). The gate is opened wide so that
  // the tail is not cut off.
  core::ParameterSet parameters;
  parameters.set("gate_probability", 0.999999);
  auto filter = makeFilter(parameters);
  const auto& s = filter->settings();
  ModelTruth truth(s.acceleration_noise_mps2, s.angular_acceleration_noise_dps2, seed);
  test::NoisyMeasurer measurer({0.05, 1.0, correlation}, seed + 100);
  constexpr int kSettle = 50, kFrames = 1050;
  double nis_sum = 0.0;
  int n = 0, above_95 = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    if (frame > 0) truth.step(0.1);
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), measurer.measure(truth.pose()));
    if (frame < kSettle) continue;
    QVERIFY(std::isfinite(estimate.innovation_nis));
    nis_sum += estimate.innovation_nis;
    above_95 += estimate.innovation_nis > 12.5916;
    ++n;
  }
  const double mean = nis_sum / n;
  const double low = *plugins::kalman::chiSquareQuantile(0.025, 6 * n) / n;
  const double high = *plugins::kalman::chiSquareQuantile(0.975, 6 * n) / n;
  QVERIFY2(mean > low && mean < high, qPrintable(QString("mean NIS %1, 95 % bounds [%2, %3]").arg(mean).arg(low).arg(high)));
  // About 5 % beyond the 95 % point (binomial sd 0.7 % for 1000 draws).
  const double share = static_cast<double>(above_95) / n;
  QVERIFY2(share > 0.025 && share < 0.075, qPrintable(QString("%1 of the NIS above 12.59").arg(share)));
}

void TestKalmanFilter::learnedPixelNoiseScalesTheMeasurement_data() {
  QTest::addColumn<bool>("use_learned");
  QTest::newRow("learned pixel noise used") << true;
  QTest::newRow("learned pixel noise ignored") << false;
}

void TestKalmanFilter::learnedPixelNoiseScalesTheMeasurement() {
  QFETCH(bool, use_learned);
  // Poses whose covariance is 100 times their real noise (a pessimistic blob-size guess) and
  // which carry the pixel noise the pipeline learned, 0.01: used, the innovations are
  // chi-square(6) again; ignored, they are about a hundred times too small.
  core::ParameterSet parameters;
  parameters.set("gate_probability", 0.999999);
  parameters.set("use_learned_pixel_noise", use_learned);
  auto filter = makeFilter(parameters);
  QVERIFY(filter);
  const auto& s = filter->settings();
  ModelTruth truth(s.acceleration_noise_mps2, s.angular_acceleration_noise_dps2, 21);
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 121);
  constexpr int kSettle = 50, kFrames = 650;
  double nis_sum = 0.0;
  int n = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    if (frame > 0) truth.step(0.1);
    core::PoseSolution solution = measurer.measure(truth.pose());
    *solution.covariance *= 100.0;
    solution.pixel_noise_factor = 0.01;
    const core::PoseEstimate estimate = filter->update(test::frameTime_ns(frame), solution);
    if (frame < kSettle) continue;
    QVERIFY(std::isfinite(estimate.innovation_nis));
    nis_sum += estimate.innovation_nis;
    ++n;
  }
  const double mean = nis_sum / n;
  const double low = *plugins::kalman::chiSquareQuantile(0.025, 6 * n) / n;
  const double high = *plugins::kalman::chiSquareQuantile(0.975, 6 * n) / n;
  if (use_learned)
    QVERIFY2(mean > low && mean < high, qPrintable(QString("mean NIS %1, 95 % bounds [%2, %3]").arg(mean).arg(low).arg(high)));
  else
    QVERIFY2(mean < 0.1 * low, qPrintable(QString("mean NIS %1 with the guess alone").arg(mean)));
}

void TestKalmanFilter::adaptiveNoiseRisesInAManoeuvre() {
  core::ParameterSet parameters;
  parameters.set("adaptive_noise", true);
  auto filter = makeFilter(parameters);
  auto fixed = makeFilter();
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 31);
  test::NoisyMeasurer same_noise({0.05, 1.0, 0.0}, 31);
  // A steady approach, then from 10 s a sideways acceleration of 1 m/s^2, five times the
  // default noise density's sigma: the constant-velocity model falls behind.
  test::ConstantVelocityTrajectory approach;
  double steady_scale = 0.0, peak_scale = 0.0;
  std::vector<double> adaptive_errors, fixed_errors;
  for (int frame = 0; frame < 140; ++frame) {
    const double t = 0.1 * frame;
    core::Pose truth = approach.at(t);
    if (t > 10.0) truth.position_m.y() += 0.5 * 1.0 * (t - 10.0) * (t - 10.0);
    const core::PoseEstimate adaptive = filter->update(test::frameTime_ns(frame), measurer.measure(truth));
    const core::PoseEstimate plain = fixed->update(test::frameTime_ns(frame), same_noise.measure(truth));
    if (frame == 100) steady_scale = filter->positionNoiseScale();
    if (frame > 100) {
      peak_scale = std::max(peak_scale, filter->positionNoiseScale());
      adaptive_errors.push_back(test::positionError_m(adaptive.pose, truth));
      fixed_errors.push_back(test::positionError_m(plain.pose, truth));
    }
  }
  QCOMPARE(fixed->positionNoiseScale(), 1.0);
  QCOMPARE(filter->attitudeNoiseScale(), 1.0);  // the attitude did nothing unexpected
  QVERIFY2(steady_scale < 1.5, qPrintable(QString("steady scale %1").arg(steady_scale)));
  QVERIFY2(peak_scale > 1.5, qPrintable(QString("peak scale %1, steady %2").arg(peak_scale).arg(steady_scale)));
  QVERIFY2(test::rms(adaptive_errors) < test::rms(fixed_errors),
           qPrintable(QString("accelerating: adaptive %1 m, fixed %2 m").arg(test::rms(adaptive_errors)).arg(test::rms(fixed_errors))));
}

void TestKalmanFilter::resetClearsEverything() {
  auto filter = makeFilter();
  test::ConstantVelocityTrajectory trajectory;
  test::NoisyMeasurer measurer({0.05, 1.0, 0.0}, 9);
  for (int frame = 0; frame < 50; ++frame) {
    core::PoseSolution measured = measurer.measure(trajectory.at(0.1 * frame));
    if (frame == 30) measured.pose.position_m.x() += 1.0;
    filter->update(test::frameTime_ns(frame), measured);
  }
  QVERIFY(filter->state());
  QVERIFY(filter->rejectedCount() >= 1);
  filter->reset();
  QVERIFY(!filter->state());
  QCOMPARE(filter->rejectedCount(), 0LL);
  QCOMPARE(filter->restartCount(), 0LL);
  // Nothing is predicted from before: no pose, no estimate; the next pose is taken as it is,
  // however far from the old track.
  QVERIFY(!filter->update(test::frameTime_ns(50), std::nullopt).valid);
  core::Pose elsewhere = trajectory.at(0.0);
  elsewhere.position_m = {3.0, -1.0, 0.5};
  const core::PoseEstimate estimate = filter->update(test::frameTime_ns(51), test::exactMeasurement(elsewhere));
  QVERIFY(estimate.valid);
  QVERIFY(!estimate.measurement_rejected);
  QVERIFY(test::positionError_m(estimate.pose, elsewhere) < 1e-12);
  QVERIFY(estimate.velocity.head<3>().isZero());
}

void TestKalmanFilter::timeRunningBackStartsOver() {
  auto filter = makeFilter();
  test::ConstantVelocityTrajectory trajectory;
  for (int frame = 0; frame < 20; ++frame)
    filter->update(test::frameTime_ns(frame), test::exactMeasurement(trajectory.at(0.1 * frame)));
  core::Pose replay = trajectory.at(0.0);
  replay.position_m.x() += 2.0;  // far outside the gate of the old track
  const core::PoseEstimate estimate = filter->update(test::frameTime_ns(0), test::exactMeasurement(replay));
  QVERIFY(estimate.valid);
  QVERIFY(!estimate.measurement_rejected);
  QVERIFY(test::positionError_m(estimate.pose, replay) < 1e-12);
}

QTEST_GUILESS_MAIN(TestKalmanFilter)
#include "tst_kalman_filter.moc"
