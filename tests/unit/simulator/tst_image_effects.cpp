// SceneRenderer's image effects, each shown on rendered pixels: motion blur elongates a moving
// LED's blob along its motion and leaves a still one alone; the fixed-pattern noise is the same
// in every frame, has the asked spread and changes with the camera seed; hot pixels stay put,
// grow with the exposure and are as many as asked; the lens blur widens toward the field edge
// by the asked factor. All off, the frames are those of a renderer without effects.
#include <QtTest>

#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>

#include "docksight/simulator/exposure_motion.hpp"
#include "docksight/simulator/scenario.hpp"
#include "docksight/simulator/simulator.hpp"
#include "rendered_measures.hpp"
#include "simulator_test_support.hpp"

using namespace docksight;
using namespace docksight::core;

namespace {

using simtest::BlobMoments;

BlobMoments momentsAround(const cv::Mat& image, const Eigen::Vector2d& centre, int half) {
  return simtest::blobMoments(image, centre, half);
}

// Only the nose LED, at night (no background), no noise, 16 bits: the blob is the LED's light.
RenderRequest singleLedAtNight(const Eigen::Vector3d& nose_point_m) {
  RenderRequest request;
  // Nose-on (yaw 180 deg): the nose LED (body x = 0.75 m) sits 0.75 m nearer the camera than
  // the body origin.
  request.pose.position_m = nose_point_m + Eigen::Vector3d(0.75, 0.0, 0.0);
  request.pose.yaw_rad = std::numbers::pi;
  request.conditions.ambient_scale = 0.0;
  request.conditions.noise = false;
  request.conditions.bit_depth = 16;
  request.conditions.hull_reflections = false;
  request.conditions.attenuation_per_m = 0.0;  // clear water: no glow, only the lens's 3 % scatter
  request.conditions.led_enabled = {true, false, false, false, false};
  return request;
}

// A bright, smooth background (16 bits, no noise, no LEDs), to see the per-pixel gain and
// offset: daylight at 10 m depth, exposed so that its brightest row holds `peak_e` electrons.
RenderRequest litBackground(SceneRenderer& renderer, double peak_e) {
  RenderRequest request = simtest::noseOnRequest(8.0);
  request.conditions.depth_m = 10.0;
  request.conditions.leds_enabled = false;
  request.conditions.noise = false;
  request.conditions.bit_depth = 16;
  request.exposure_us = 1000.0;
  auto probe = renderer.render(request);
  if (!probe) qFatal("render: %s", probe.error().c_str());
  double brightest = 0.0;
  cv::minMaxLoc(probe->image, nullptr, &brightest);
  if (!(brightest > 100.0) || brightest >= 65535.0) qFatal("background probe out of range: %g DN", brightest);
  request.exposure_us = std::round(1000.0 * peak_e / (brightest * 18000.0 / 65535.0));
  return request;
}

// A dark frame: no light at all, only the sensor's own charge.
RenderRequest darkFrame(double exposure_us) {
  RenderRequest request = simtest::noseOnRequest(8.0);
  request.conditions.ambient_scale = 0.0;
  request.conditions.leds_enabled = false;
  request.conditions.noise = false;
  request.conditions.bit_depth = 16;
  request.exposure_us = exposure_us;
  return request;
}

cv::Mat electronsOf(const Frame& frame, int bit_depth) {
  cv::Mat values;
  const double full_scale = std::pow(2.0, bit_depth) - 1.0;
  frame.image.convertTo(values, CV_64F, 18000.0 / full_scale);  // full well = full scale at 0 dB
  return values;
}

double correlation(const cv::Mat& a, const cv::Mat& b) {
  cv::Scalar mean_a, sd_a, mean_b, sd_b;
  cv::meanStdDev(a, mean_a, sd_a);
  cv::meanStdDev(b, mean_b, sd_b);
  const cv::Mat products = (a - mean_a[0]).mul(b - mean_b[0]);
  return cv::mean(products)[0] / (sd_a[0] * sd_b[0]);
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size == b.size && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

}  // namespace

class TestImageEffects final : public QObject {
  Q_OBJECT

 private:
  CameraModel camera_ = simtest::shippedCamera();
  UuvModel uuv_ = simtest::shippedUuv();

  Frame render(SceneRenderer& renderer, const RenderRequest& request) {
    auto frame = renderer.render(request);
    if (!frame) qFatal("render: %s", frame.error().c_str());
    return std::move(frame).value();
  }

 private Q_SLOTS:
  // Off (the defaults) and zero are the renderer without effects, bit for bit; so is an end
  // pose without motion blur.
  void noEffectsChangeNothing() {
    SceneRenderer plain(camera_, uuv_);
    SceneRenderer zero(camera_, uuv_);
    QVERIFY(zero.setImageEffects(ImageEffects{}));
    RenderRequest request = simtest::noseOnRequest(6.0, 20.0);
    request.conditions.depth_m = 5.0;
    request.exposure_us = plain.autoExposure_us(request) * 10.0;
    const Frame a = render(plain, request);
    request.end_pose = request.pose;
    request.end_pose->position_m.y() += 0.3;
    const Frame b = render(zero, request);
    QVERIFY(identical(a.image, b.image));
  }

  void motionBlurElongatesAlongTheMotion_data() {
    QTest::addColumn<double>("move_mu_m");
    QTest::addColumn<double>("move_nu_m");
    QTest::newRow("across") << 0.06 << 0.0;
    QTest::newRow("diagonal") << 0.04 << -0.03;
    QTest::newRow("down, short") << 0.0 << 0.02;
  }
  void motionBlurElongatesAlongTheMotion() {
    QFETCH(double, move_mu_m);
    QFETCH(double, move_nu_m);
    SceneRenderer still(camera_, uuv_);
    SceneRenderer blurred(camera_, uuv_);
    ImageEffects effects;
    effects.motion_blur = true;
    QVERIFY(blurred.setImageEffects(effects));
    RenderRequest request = singleLedAtNight({7.0, 0.05, 0.02});
    request.exposure_us = still.autoExposure_us(request, 0.5);
    request.end_pose = request.pose;
    request.end_pose->position_m += Eigen::Vector3d(0.0, move_mu_m, move_nu_m);
    const Eigen::Vector2d start = *camera_.project(request.pose.toCamera(uuv_.leds[0].position_m));
    const Eigen::Vector2d end = *camera_.project(request.end_pose->toCamera(uuv_.leds[0].position_m));
    const Eigen::Vector2d travel = end - start;
    const Eigen::Vector2d middle = 0.5 * (start + end);

    RenderRequest at_rest = request;
    at_rest.end_pose.reset();
    const BlobMoments sharp = momentsAround(render(still, at_rest).image, start, 20);
    const Frame frame = render(blurred, request);
    const BlobMoments streak = momentsAround(frame.image, middle, 20);
    // The truth is the pose at the start of the exposure; the streak is centred on its middle.
    QVERIFY((frame.truth->leds[0].pixel - start).norm() < 1e-9);
    QVERIFY2((streak.centroid - middle).norm() < 0.05, qPrintable(QString("centroid off the middle by %1 px")
                                                                    .arg((streak.centroid - middle).norm())));
    // A uniform streak of length L adds L^2 / 12 along the motion and nothing across it.
    const Eigen::Vector2d along = travel.normalized();
    const Eigen::Vector2d across(-along.y(), along.x());
    const double added_along = along.dot((streak.covariance - sharp.covariance) * along);
    const double added_across = across.dot((streak.covariance - sharp.covariance) * across);
    const double expected = travel.squaredNorm() / 12.0;
    qInfo("travel %.2f px: variance along +%.3f px^2 (L^2/12 = %.3f), across %+.4f px^2", travel.norm(), added_along,
          expected, added_across);
    QVERIFY2(std::abs(added_along - expected) < 0.05 * expected + 0.02,
             qPrintable(QString("variance along the motion grew by %1 px^2, expected %2").arg(added_along).arg(expected)));
    QVERIFY2(std::abs(added_across) < 0.01 * expected + 0.02, qPrintable(QString("variance across grew by %1 px^2").arg(added_across)));
    // The light is spread, not lost.
    QVERIFY(std::abs(streak.total / sharp.total - 1.0) < 0.01);
  }

  // A UUV still during the exposure gives the same frame with motion blur on as off.
  void motionBlurLeavesAStillLedAlone() {
    SceneRenderer plain(camera_, uuv_);
    SceneRenderer blurred(camera_, uuv_);
    ImageEffects effects;
    effects.motion_blur = true;
    QVERIFY(blurred.setImageEffects(effects));
    RenderRequest request = simtest::noseOnRequest(5.0, 15.0);
    request.exposure_us = plain.autoExposure_us(request) * 5.0;
    const Frame a = render(plain, request);
    request.end_pose = request.pose;
    QVERIFY(identical(a.image, render(blurred, request).image));
    // Nearly still (a micrometre): the blob keeps its shape.
    request.conditions.noise = false;
    request.conditions.led_enabled = {true, false, false, false, false};
    request.end_pose.reset();
    const Eigen::Vector2d pixel = *camera_.project(request.pose.toCamera(uuv_.leds[0].position_m));
    const BlobMoments sharp = momentsAround(render(plain, request).image, pixel, 8);
    request.end_pose = request.pose;
    request.end_pose->position_m.y() += 1e-6;
    const BlobMoments nearly = momentsAround(render(blurred, request).image, pixel, 8);
    QVERIFY((nearly.covariance - sharp.covariance).norm() < 1e-3);
  }

  // An end pose far away or behind the camera renders (as far as the LED stays in view); moving
  // away, the LED gives no more light than when still.
  void motionBlurToWildEndPosesIsSafe_data() {
    QTest::addColumn<double>("end_xi_m");
    QTest::addColumn<double>("end_mu_m");
    QTest::addColumn<bool>("moving_away");
    QTest::newRow("a kilometre across") << 7.0 << 1000.0 << true;
    QTest::newRow("behind the camera") << -5.0 << 0.0 << false;  // passes the lens on its way
    QTest::newRow("1e12 m away") << 1e12 << 1e12 << true;
  }
  void motionBlurToWildEndPosesIsSafe() {
    QFETCH(double, end_xi_m);
    QFETCH(double, end_mu_m);
    QFETCH(bool, moving_away);
    SceneRenderer renderer(camera_, uuv_);
    ImageEffects effects;
    effects.motion_blur = true;
    QVERIFY(renderer.setImageEffects(effects));
    RenderRequest request = singleLedAtNight({7.0, 0.0, 0.0});
    request.exposure_us = renderer.autoExposure_us(request, 0.5);
    const Eigen::Vector2d start = *camera_.project(request.pose.toCamera(uuv_.leds[0].position_m));
    const double still = momentsAround(render(renderer, request).image, start, 20).total;
    request.end_pose = request.pose;
    request.end_pose->position_m = Eigen::Vector3d(end_xi_m, end_mu_m, 0.0);
    const Frame frame = render(renderer, request);
    QCOMPARE(frame.image.cols, camera_.width_px);
    if (moving_away) QVERIFY(cv::sum(frame.image)[0] <= 1.01 * still);
  }

  // The end pose of an exposure: part of the way to the next sample in a moving scenario,
  // carried on past the last sample, none for a matrix of still poses.
  void exposureEndPoseFollowsTheScenario() {
    ScenarioOptions options;
    options.frames = 20;
    auto docking = makeScenario("docking", options);
    QVERIFY(docking.isOk());
    const Scenario& scenario = *docking.value();
    QVERIFY(scenario.movesBetweenSamples());
    const ScenarioSample here = *scenario.sample(4), next = *scenario.sample(5);
    const double period_us = static_cast<double>(next.timestamp_ns - here.timestamp_ns) * 1e-3;
    const auto end = exposureEndPose(scenario, 4, 0.25 * period_us);
    QVERIFY(end.has_value());
    QVERIFY((end->position_m - (here.pose.position_m + 0.25 * (next.pose.position_m - here.pose.position_m))).norm() < 1e-12);
    QVERIFY(std::abs(end->yaw_rad - (here.pose.yaw_rad + 0.25 * wrapAngle(next.pose.yaw_rad - here.pose.yaw_rad))) < 1e-3);
    const auto whole = exposureEndPose(scenario, 4, period_us);
    QVERIFY(whole && (whole->position_m - next.pose.position_m).norm() < 1e-12);
    QVERIFY(std::abs(wrapAngle(whole->yaw_rad - next.pose.yaw_rad)) < 1e-9);
    // Past the last sample: the last step's motion carried on.
    const ScenarioSample last = *scenario.sample(19), before = *scenario.sample(18);
    const auto after = exposureEndPose(scenario, 19, 0.5 * period_us);
    QVERIFY(after && (after->position_m - (last.pose.position_m + 0.5 * (last.pose.position_m - before.pose.position_m))).norm() < 1e-9);

    auto barge = makeScenario("barge", options);
    QVERIFY(barge.isOk() && !barge.value()->movesBetweenSamples());
    QVERIFY(!exposureEndPose(*barge.value(), 1, 0.5 * period_us).has_value());  // the next pose is another station
    QVERIFY(!exposureEndPose(scenario, 4, -1.0).has_value());
  }

  void fixedPatternIsTheSameInEveryFrame() {
    SceneRenderer plain(camera_, uuv_);
    SceneRenderer patterned(camera_, uuv_);
    ImageEffects effects;
    effects.prnu_fraction = 0.02;
    effects.dsnu_e = 12.0;
    effects.camera_seed = 7;
    QVERIFY(patterned.setImageEffects(effects));
    RenderRequest request = litBackground(plain, 12000.0);
    const cv::Mat flat = electronsOf(render(plain, request), 16);
    // The background brightens toward the top of the image; the gain's part of the pattern
    // follows it, so its spread is PRNU times the RMS level.
    const double level_e = std::sqrt(cv::mean(flat.mul(flat))[0]);
    double darkest = 0.0, brightest = 0.0;
    cv::minMaxLoc(flat, &darkest, &brightest);
    QVERIFY2(darkest > 1000.0 && brightest < 0.8 * 18000.0, qPrintable(QString("background %1..%2 e-").arg(darkest).arg(brightest)));

    const cv::Mat first = electronsOf(render(patterned, request), 16) - flat;
    request.frame_index = 9;
    request.timestamp_ns = 900'000'000;
    const cv::Mat later = electronsOf(render(patterned, request), 16) - flat;
    QCOMPARE(cv::norm(first, later, cv::NORM_INF), 0.0);

    // Spread: sqrt((PRNU x level)^2 + DSNU^2), quantisation (1/3.64 e- steps) aside.
    cv::Scalar mean, sd;
    cv::meanStdDev(first, mean, sd);
    const double expected = std::hypot(effects.prnu_fraction * level_e, effects.dsnu_e);
    qInfo("pattern RMS %.2f e- (expected %.2f), mean %.3f e-", sd[0], expected, mean[0]);
    QVERIFY2(std::abs(sd[0] / expected - 1.0) < 0.03,
             qPrintable(QString("pattern RMS %1 e-, expected %2 e-").arg(sd[0]).arg(expected)));
    QVERIFY(std::abs(mean[0]) < 0.05 * expected);

    // Another camera seed, another pattern of the same spread.
    effects.camera_seed = 8;
    QVERIFY(patterned.setImageEffects(effects));
    const cv::Mat other = electronsOf(render(patterned, request), 16) - flat;
    cv::meanStdDev(other, mean, sd);
    QVERIFY(std::abs(sd[0] / expected - 1.0) < 0.03);
    QVERIFY2(std::abs(correlation(first, other)) < 0.02, qPrintable(QString::number(correlation(first, other))));
    effects.camera_seed = 7;  // and back: the first camera again
    QVERIFY(patterned.setImageEffects(effects));
    QCOMPARE(cv::norm(electronsOf(render(patterned, request), 16) - flat, first, cv::NORM_INF), 0.0);
  }

  void fixedPatternParts_data() {
    QTest::addColumn<double>("prnu_fraction");
    QTest::addColumn<double>("dsnu_e");
    QTest::newRow("gain only") << 0.01 << 0.0;
    QTest::newRow("offset only") << 0.0 << 25.0;
  }
  // Each part alone has its own spread: the gain's grows with the signal, the offset's does not.
  void fixedPatternParts() {
    QFETCH(double, prnu_fraction);
    QFETCH(double, dsnu_e);
    SceneRenderer plain(camera_, uuv_);
    SceneRenderer patterned(camera_, uuv_);
    ImageEffects effects;
    effects.prnu_fraction = prnu_fraction;
    effects.dsnu_e = dsnu_e;
    QVERIFY(patterned.setImageEffects(effects));
    for (const double peak_e : {4000.0, 12000.0}) {
      const RenderRequest request = litBackground(plain, peak_e);
      const double exposure_us = request.exposure_us;
      const cv::Mat flat = electronsOf(render(plain, request), 16);
      const cv::Mat pattern = electronsOf(render(patterned, request), 16) - flat;
      cv::Scalar mean, sd;
      cv::meanStdDev(pattern, mean, sd);
      const double expected = prnu_fraction > 0.0 ? prnu_fraction * std::sqrt(cv::mean(flat.mul(flat))[0]) : dsnu_e;
      QVERIFY2(std::abs(sd[0] / expected - 1.0) < 0.03,
               qPrintable(QString("at %1 us: RMS %2 e-, expected %3 e-").arg(exposure_us).arg(sd[0]).arg(expected)));
    }
  }

  // With noise on, each frame differs from the frame a uniform sensor gives by the same pattern,
  // while the noise itself changes from frame to frame.
  void fixedPatternIsTheSameUnderNoise() {
    SceneRenderer patterned(camera_, uuv_);
    ImageEffects effects;
    effects.prnu_fraction = 0.01;
    effects.dsnu_e = 30.0;
    QVERIFY(patterned.setImageEffects(effects));
    SceneRenderer plain(camera_, uuv_);
    RenderRequest request = litBackground(plain, 8000.0);
    const cv::Mat pattern = electronsOf(render(patterned, request), 16) - electronsOf(render(plain, request), 16);
    request.conditions.noise = true;
    std::vector<cv::Mat> noisy;
    for (const std::uint64_t frame_index : {3u, 9u}) {
      request.frame_index = frame_index;
      request.timestamp_ns = static_cast<std::int64_t>(frame_index) * 100'000'000;
      const cv::Mat uniform = electronsOf(render(plain, request), 16);
      const cv::Mat with_pattern = electronsOf(render(patterned, request), 16);
      QVERIFY2(correlation(with_pattern - uniform, pattern) > 0.95,
               qPrintable(QString::number(correlation(with_pattern - uniform, pattern))));
      noisy.push_back(uniform);
    }
    cv::Scalar mean, sd;
    cv::meanStdDev(noisy[1] - noisy[0], mean, sd);
    QVERIFY2(sd[0] > 50.0, qPrintable(QString::number(sd[0])));  // shot noise of ~5000 e-, twice
  }

  void hotPixelsStayPutAndGrowWithExposure() {
    SceneRenderer renderer(camera_, uuv_);
    ImageEffects effects;
    effects.hot_pixel_fraction = 0.001;
    effects.hot_pixel_dark_current_e_per_s = 2000.0;
    effects.camera_seed = 3;
    QVERIFY(renderer.setImageEffects(effects));
    const cv::Mat short_dark = electronsOf(render(renderer, darkFrame(100000.0)), 16);
    RenderRequest later = darkFrame(100000.0);
    later.frame_index = 12;
    const cv::Mat short_again = electronsOf(render(renderer, later), 16);
    const cv::Mat long_dark = electronsOf(render(renderer, darkFrame(200000.0)), 16);
    // Hot: far above the 0.5 e-/s of the others (at least 100 e- in 0.1 s).
    const cv::Mat hot = short_dark > 50.0;
    const int count = cv::countNonZero(hot);
    QCOMPARE(count, static_cast<int>(std::lround(0.001 * camera_.width_px * camera_.height_px)));
    QCOMPARE(cv::countNonZero(hot != (short_again > 50.0)), 0);  // the same pixels every frame
    QCOMPARE(cv::countNonZero(hot != (long_dark > 50.0)), 0);
    // Twice the exposure, twice the charge (pixel by pixel), within the quantisation.
    for (int y = 0; y < hot.rows; ++y)
      for (int x = 0; x < hot.cols; ++x) {
        if (hot.at<std::uint8_t>(y, x) == 0) continue;
        const double a = short_dark.at<double>(y, x), b = long_dark.at<double>(y, x);
        QVERIFY2(std::abs(b - 2.0 * a) < 1.0, qPrintable(QString("(%1, %2): %3 e- then %4 e-").arg(x).arg(y).arg(a).arg(b)));
        QVERIFY(a > 100.0 - 1.0 && a < 300.0 + 1.0);  // 2000 e-/s +-50 % over 0.1 s
      }
    // With noise, they are still where they were, standing far out of the dark noise.
    RenderRequest noisy = darkFrame(100000.0);
    noisy.conditions.noise = true;
    noisy.frame_index = 5;
    // 45 e- is beyond the deepest read-noise deviate (8 e- x 4.3) and 4.3 sigma below the
    // faintest hot pixel.
    const cv::Mat seen = electronsOf(render(renderer, noisy), 16) > 45.0;
    QCOMPARE(cv::countNonZero(hot != seen), 0);
    // Another camera seed: other positions.
    effects.camera_seed = 4;
    QVERIFY(renderer.setImageEffects(effects));
    const cv::Mat elsewhere = electronsOf(render(renderer, darkFrame(100000.0)), 16) > 50.0;
    QCOMPARE(cv::countNonZero(elsewhere), count);
    QVERIFY(cv::countNonZero(hot & elsewhere) < count / 10);
  }

  // The same LED at the same range, on the axis and near a corner: the blob's variance grows by
  // what sigma(r) = sigma0 (1 + g (r / r_corner)^2) adds to the core's.
  void pointSpreadWidensTowardTheEdge_data() {
    QTest::addColumn<double>("growth");
    QTest::newRow("none") << 0.0;
    QTest::newRow("0.5") << 0.5;
    QTest::newRow("1.5") << 1.5;
  }
  void pointSpreadWidensTowardTheEdge() {
    QFETCH(double, growth);
    SceneRenderer renderer(camera_, uuv_);
    ImageEffects effects;
    effects.edge_psf_growth = growth;
    QVERIFY(renderer.setImageEffects(effects));
    const double range_m = 9.0;
    const auto blobAt = [&](const Eigen::Vector2d& pixel) {
      const auto ray = camera_.unproject(pixel);
      if (!ray) qFatal("no ray");
      RenderRequest request = singleLedAtNight(ray->origin_m + range_m * ray->direction);
      request.exposure_us = renderer.autoExposure_us(request, 0.3);
      return momentsAround(render(renderer, request).image, pixel, 10);
    };
    const Eigen::Vector2d centre(camera_.p0_px + 0.3, camera_.q0_px - 0.2);
    const Eigen::Vector2d edge(40.3, 469.8);  // the same place in its pixel as the centre's
    const BlobMoments at_centre = blobAt(centre);
    const BlobMoments at_edge = blobAt(edge);
    const double r_corner = std::hypot(camera_.p0_px + 0.5, camera_.q0_px + 0.5);
    const auto sigmaAt = [&](const Eigen::Vector2d& pixel) {
      const double r = (pixel - Eigen::Vector2d(camera_.p0_px, camera_.q0_px)).norm() / r_corner;
      const double emitter_px = camera_.fx_px * 0.002 / range_m;  // the 2 mm emitter, about
      return std::hypot(0.7 * (1.0 + growth * r * r), emitter_px);
    };
    // The core carries all but the lens's scatter (3 %); the scatter is the same everywhere.
    const double expected = (1.0 - 0.03) * (std::pow(sigmaAt(edge), 2) - std::pow(sigmaAt(centre), 2));
    const double measured = 0.5 * (at_edge.covariance.trace() - at_centre.covariance.trace());
    qInfo("edge blob variance +%.3f px^2 (expected %.3f); core sigma %.3f px at the edge, %.3f px at the centre", measured,
          expected, sigmaAt(edge), sigmaAt(centre));
    QVERIFY2(std::abs(measured - expected) < 0.05 * expected + 0.02,
             qPrintable(QString("variance grew by %1 px^2 at the edge, expected %2").arg(measured).arg(expected)));
    // Round, not stretched.
    QVERIFY(std::abs(at_edge.covariance(0, 0) - at_edge.covariance(1, 1)) < 0.05 * at_edge.covariance(0, 0) + 0.02);
  }

  void outOfRangeEffectsAreRefused_data() {
    QTest::addColumn<QString>("field");
    QTest::addColumn<double>("value");
    QTest::newRow("negative PRNU") << "prnu_fraction" << -0.01;
    QTest::newRow("PRNU of 1") << "prnu_fraction" << 1.0;
    QTest::newRow("NaN DSNU") << "dsnu_e" << std::numeric_limits<double>::quiet_NaN();
    QTest::newRow("a tenth hot") << "hot_pixel_fraction" << 0.1;
    QTest::newRow("negative hot current") << "hot_pixel_dark_current_e_per_s" << -5.0;
    QTest::newRow("edge growth 100") << "edge_psf_growth" << 100.0;
  }
  void outOfRangeEffectsAreRefused() {
    QFETCH(QString, field);
    QFETCH(double, value);
    SceneRenderer renderer(camera_, uuv_);
    ImageEffects good;
    good.dsnu_e = 3.0;
    QVERIFY(renderer.setImageEffects(good));
    ImageEffects bad;
    if (field == "prnu_fraction") bad.prnu_fraction = value;
    if (field == "dsnu_e") bad.dsnu_e = value;
    if (field == "hot_pixel_fraction") bad.hot_pixel_fraction = value;
    if (field == "hot_pixel_dark_current_e_per_s") bad.hot_pixel_dark_current_e_per_s = value;
    if (field == "edge_psf_growth") bad.edge_psf_growth = value;
    const Status refused = renderer.setImageEffects(bad);
    QVERIFY(!refused);
    QVERIFY2(refused.message().find(field.toStdString()) != std::string::npos, refused.message().c_str());
    QVERIFY(renderer.imageEffects() == good);  // the previous effects are kept
    RenderRequest request = simtest::noseOnRequest(8.0);
    request.end_pose = request.pose;
    request.end_pose->position_m.x() = std::numeric_limits<double>::infinity();
    QVERIFY(!renderer.render(request).isOk());  // a bad end pose is an error, not a crash
  }
};

QTEST_GUILESS_MAIN(TestImageEffects)
#include "tst_image_effects.moc"
