#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <opencv2/core.hpp>

#include "docksight/simulator/simulator.hpp"
#include "docksight/simulator/exposure_motion.hpp"
#include "docksight/units.hpp"
#include "background_clutter.hpp"
#include "colour_model.hpp"
#include "dock_structures.hpp"
#include "electron_image.hpp"
#include "fixed_pattern.hpp"
#include "led_emission.hpp"
#include "occlusion.hpp"
#include "optics.hpp"
#include "other_sources.hpp"
#include "psf_raster.hpp"
#include "random.hpp"
#include "sensor_model.hpp"
#include "water_model.hpp"

namespace docksight::core {

using namespace simulator;

namespace {

// Noise stream purposes, so that changing one use of randomness never shifts another.
constexpr std::uint64_t kSensorNoiseStream = 1;
constexpr std::uint64_t kClutterStream = 2;
// A colour camera's channels: their own sensor noise streams (B, G, R).
constexpr std::uint64_t kColourNoiseStream = 16;

// What the renderer needs to know about one LED's light at the camera, per second.
struct LedLight final {
  LedAppearance appearance;
  double direct_e_per_s = 0.0;   // sharp image (zero when the centre is hidden)
  double glow_e_per_s = 0.0;     // forward-scatter glow reaching the lens
  double core_sigma_px = kOpticsBlurSigma_px;
  double glow_gamma_px = 1.0;
};

// Where the LED's light seems to come from (uuv_model.hpp, Led::apparent_centre_m_per_rad):
// moved across the LED's axis towards the camera in proportion to the off-axis angle.
Eigen::Vector3d apparentCentre_m(const Led& led, const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                                 const Eigen::Vector3d& to_camera, double off_axis_rad) {
  if (led.apparent_centre_m_per_rad == 0.0) return point;
  const Eigen::Vector3d across = to_camera - to_camera.dot(axis) * axis;
  if (!(across.norm() > 1e-12)) return point;  // seen along the axis: no side to move to
  return point + led.apparent_centre_m_per_rad * off_axis_rad * across.normalized();
}

// Which parts of an LED's light to draw: the sharp core, and the wide parts (the lens's scatter,
// the water's glow and the hull's reflection) that motion blur needs fewer sub-poses for.
enum LedParts : unsigned { kCorePart = 1u, kWidePart = 2u, kAllParts = 3u };

bool samePose(const Pose& a, const Pose& b) {
  return a.position_m == b.position_m && a.roll_rad == b.roll_rad && a.pitch_rad == b.pitch_rad && a.yaw_rad == b.yaw_rad;
}

// Share of a pixel-integrated Gaussian falling on its centre pixel.
double centrePixelShare(double sigma_px) {
  const double one_d = std::erf(0.5 / (std::sqrt(2.0) * sigma_px));
  return one_d * one_d;
}

// Extended sources (the water, structures, fish) in colour channel `channel` relative to the
// mono camera's signal; -1 is the mono camera itself.
double extendedChannelScale(int channel) {
  if (channel < 0) return 1.0;
  const auto k = static_cast<std::size_t>(channel);
  return kNeutralChannelShare[k] * kColourFilterResponse[k];
}

// Significant bits the frames are read out with: a colour camera in 16-bit words (bgr16) reads
// at least 12 bits.
int readoutBits(const SceneConditions& conditions, const CameraModel& camera) {
  if (conditions.analogue_interlaced) return 8;
  if (camera.pixel_format == PixelFormat::Bgr16 && conditions.bit_depth == 8) return 12;
  return conditions.bit_depth;
}

}  // namespace

struct SceneRenderer::Impl final {
  CameraModel camera;
  UuvModel uuv;
  // The working electron images: one for a mono camera, B, G, R for a colour one.
  std::array<ElectronImage, kColourChannels> images;
  ElectronImage* target = &images[0];  // the image drawLed draws into
  int channel = -1;                    // its colour channel; -1: mono
  DockStructures structures;
  cv::Mat3f structure_radiance;
  BackgroundClutter clutter;
  ImageEffects effects;
  FixedPattern fixed_pattern;
  double corner_radius_px = 1.0;  // principal point to the farthest image corner
  // Background electrons per second per pixel, by row, for the cached conditions.
  std::vector<double> background_rate;
  double cached_depth_m = -1.0;
  double cached_diffuse = -1.0;
  double cached_ambient = -1.0;

  double pixelSolidAngle_sr() const { return 1.0 / (camera.fx_px * camera.fy_px); }

  double elevationUp_rad(double row_px) const { return -std::atan((row_px - camera.q0_px) / camera.fy_px); }

  const std::vector<double>& backgroundRates(const SceneConditions& conditions) {
    if (background_rate.size() != static_cast<std::size_t>(camera.height_px) ||
        cached_depth_m != conditions.depth_m || cached_diffuse != conditions.diffuse_attenuation_per_m ||
        cached_ambient != conditions.ambient_scale) {
      background_rate.resize(static_cast<std::size_t>(camera.height_px));
      const double pixel_sr = pixelSolidAngle_sr();
      for (int y = 0; y < camera.height_px; ++y) {
        const double radiance = simulator::backgroundRadiance_nit(conditions, elevationUp_rad(y));
        background_rate[static_cast<std::size_t>(y)] = extendedSourceRate_e_per_s(radiance, pixel_sr);
      }
      cached_depth_m = conditions.depth_m;
      cached_diffuse = conditions.diffuse_attenuation_per_m;
      cached_ambient = conditions.ambient_scale;
    }
    return background_rate;
  }

  LedAppearance appearanceOf(std::size_t index, const RenderRequest& request) const {
    const Led& led = uuv.leds[index];
    const SceneConditions& conditions = request.conditions;
    LedAppearance appearance;
    const Eigen::Vector3d point = request.pose.toCamera(led.position_m);
    appearance.range_m = point.norm();
    const Eigen::Vector3d axis_body = led.direction.norm() > 0.0 ? led.direction.normalized() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d axis = request.pose.rotation() * axis_body;
    const Eigen::Vector3d to_camera = -point.normalized();
    appearance.off_axis_angle_rad = std::acos(std::clamp(axis.dot(to_camera), -1.0, 1.0));
    if (const auto pixel = camera.project(apparentCentre_m(led, point, axis, to_camera, appearance.off_axis_angle_rad))) {
      appearance.in_front = true;
      appearance.pixel = *pixel;
    }
    appearance.flash_share = conditions.flashShareOf(led, static_cast<long long>(request.frame_index));
    appearance.lit = conditions.enabledOf(index) && conditions.currentOf_ma(index) > 0.0 && appearance.flash_share > 0.0;
    appearance.emitting_towards_camera = appearance.off_axis_angle_rad < 0.5 * std::numbers::pi;
    appearance.occlusion_depth_m = occlusionDepth_m(request.pose, uuv.hull, led);
    appearance.halo_fraction = edgeGlowFraction(appearance.occlusion_depth_m);
    return appearance;
  }

  bool colour() const { return isColour(camera.pixel_format); }

  // The share of a `colour` light's signal that channel `ch` collects (1 for the mono camera,
  // -1) and the water's attenuation of it there.
  std::pair<double, double> channelShareAndAttenuation(LedColour colour, const SceneConditions& conditions, int ch) const {
    if (ch < 0) return {1.0, conditions.attenuation_per_m * colourAttenuationFactor(colour)};
    const auto k = static_cast<std::size_t>(ch);
    return {ledChannelShare(colour)[k] * kColourFilterResponse[k], channelAttenuation_per_m(conditions)[k]};
  }

  // A point light of `intensity_cd` towards the camera at `range_m` through water attenuating
  // by `attenuation_per_m`, seen at `pixel` from an emitter `emitter_radius_m` in radius: its
  // sharp image, the water's forward-scatter glow and their spreads.
  void setPointLight(LedLight& light, double intensity_cd, double attenuation_per_m, double range_m,
                     const Eigen::Vector2d& pixel, double emitter_radius_m) const {
    const double illuminance = intensity_cd / (range_m * range_m);
    const double rate = pointSourceRate_e_per_s(illuminance);
    const PointSourceLight water = pointSourceTransmission(attenuation_per_m, range_m);
    light.direct_e_per_s = rate * water.direct_fraction;
    light.glow_e_per_s = rate * water.glow_fraction;
    const double emitter_px = camera.fx_px * emitter_radius_m / range_m;
    light.core_sigma_px = std::hypot(kOpticsBlurSigma_px * edgeBlurFactor(pixel), emitter_px);
    light.glow_gamma_px = std::max(1.0, camera.fx_px * water.glow_halfwidth_rad);
  }

  // The light of LED `index` as channel `ch` sees it (-1: the mono camera).
  LedLight lightOf(std::size_t index, const RenderRequest& request, int ch = -1) const {
    const Led& led = uuv.leds[index];
    const SceneConditions& conditions = request.conditions;
    LedLight light;
    light.appearance = appearanceOf(index, request);
    const LedAppearance& a = light.appearance;
    if (!a.in_front || !a.lit || !a.emitting_towards_camera || !(a.range_m > 0.0)) return light;
    double flux = ledFlux_lm(conditions.currentOf_ma(index)) * colourSignalFactor(led.colour);
    if (conditions.led_flux_scale != 1.0) flux *= conditions.led_flux_scale;
    flux *= a.flash_share;
    const auto [share, attenuation_per_m] = channelShareAndAttenuation(led.colour, conditions, ch);
    flux *= share;
    const double intensity = ledIntensity_cd(flux, patternExponent(degToRad(conditions.viewing_angle_deg)),
                                             a.off_axis_angle_rad);
    setPointLight(light, intensity, attenuation_per_m, a.range_m, a.pixel, kLedEmitterRadius_m);
    if (a.occlusion_depth_m > 0.0) light.direct_e_per_s = 0.0;
    light.glow_e_per_s *= a.halo_fraction;
    return light;
  }

  // A stray lamp (Distractor::intensity_cd) at scenario time `t_s`: white light through the same
  // optics and water as an LED's, so that in turbid water it glows as an LED does.
  void drawLamp(const Distractor& lamp, const SceneConditions& conditions, double t_s, double exposure_s) {
    const Eigen::Vector3d where = lamp.position_m + t_s * lamp.velocity_m_per_s;
    const auto pixel = camera.project(where);
    const double range_m = where.norm();
    if (!pixel || !(range_m > 0.0)) return;
    const auto [share, attenuation_per_m] = channelShareAndAttenuation(LedColour::White, conditions, channel);
    LedLight light;
    setPointLight(light, lamp.intensity_cd * share, attenuation_per_m, range_m, *pixel, lamp.radius_m);
    drawPointLight(light, *pixel, exposure_s, conditions.veiling_glare, kAllParts);
  }

  // A point light's sharp core (kCorePart) and its wide parts (kWidePart: the lens's scatter,
  // the water's glow, the veiling glare) at `pixel` over `exposure_s` seconds.
  void drawPointLight(const LedLight& light, const Eigen::Vector2d& pixel, double exposure_s, const VeilingGlare& glare,
                      unsigned parts) {
    ElectronImage& image = *target;
    const double direct_e = light.direct_e_per_s * exposure_s;
    if ((parts & kCorePart) != 0u)
      addIntegratedGaussian(image, pixel, light.core_sigma_px, direct_e * (1.0 - kLensScatterFraction - glare.fraction));
    if ((parts & kWidePart) == 0u) return;
    addMoffat(image, pixel, kLensScatterGamma_px, direct_e * kLensScatterFraction);
    addMoffat(image, pixel, light.glow_gamma_px, light.glow_e_per_s * exposure_s);
    if (glare.fraction > 0.0)
      addMoffat(image, pixel, std::max(1.0, camera.fx_px * glare.width_rad), direct_e * glare.fraction);
  }

  // How much wider the lens blur is at `pixel` than on the axis (ImageEffects::edge_psf_growth).
  double edgeBlurFactor(const Eigen::Vector2d& pixel) const {
    if (!(effects.edge_psf_growth > 0.0)) return 1.0;
    const double r = std::hypot(pixel.x() - camera.p0_px, pixel.y() - camera.q0_px) / corner_radius_px;
    return 1.0 + effects.edge_psf_growth * r * r;
  }

  void updateCornerRadius() {
    // Pixel centres are whole numbers, so the image's edges lie half a pixel beyond them.
    const double left = camera.p0_px + 0.5, right = camera.width_px - 0.5 - camera.p0_px;
    const double top = camera.q0_px + 0.5, bottom = camera.height_px - 0.5 - camera.q0_px;
    corner_radius_px = std::max(1.0, std::hypot(std::max(std::abs(left), std::abs(right)),
                                                std::max(std::abs(top), std::abs(bottom))));
  }

  // Draws LED `index` as seen at `at` (its pose and conditions) over `exposure_s` seconds.
  void drawLed(std::size_t index, const RenderRequest& at, double exposure_s, unsigned parts) {
    ElectronImage& image = *target;
    const LedLight light = lightOf(index, at, channel);
    const Eigen::Vector2d& pixel = light.appearance.pixel;
    drawPointLight(light, pixel, exposure_s, at.conditions.veiling_glare, parts);
    if ((parts & kWidePart) == 0u) return;

    // Reflection on the hull beside a fin LED at short range.
    const SceneConditions& conditions = at.conditions;
    const Led& led = uuv.leds[index];
    const double off_axis_m = std::hypot(led.position_m.y(), led.position_m.z());
    if (conditions.hull_reflections && light.appearance.lit && light.appearance.in_front &&
        light.appearance.range_m < kHullReflectionMaxRange_m && off_axis_m > uuv.hull.radius_m) {
      const Eigen::Vector3d normal(0.0, led.position_m.y() / off_axis_m, led.position_m.z() / off_axis_m);
      const Eigen::Vector3d spot = Eigen::Vector3d(led.position_m.x(), 0.0, 0.0) + uuv.hull.radius_m * normal;
      const Eigen::Vector3d camera_body = at.pose.rotation().transpose() * (-at.pose.position_m);
      if (normal.dot(camera_body - spot) > 0.0) {
        const Eigen::Vector3d spot_camera = at.pose.toCamera(spot);
        if (const auto spot_px = camera.project(spot_camera)) {
          const double radius_px = std::max(0.7, camera.fx_px * kHullReflectionRadius_m / spot_camera.norm());
          const double total_e = kHullReflectionFraction * (light.direct_e_per_s + light.glow_e_per_s) * exposure_s;
          addGaussianBlob(image, *spot_px, radius_px, total_e / (std::numbers::pi * radius_px * radius_px));
        }
      }
    }
  }

  // LED `index` moving from request.pose to `end_pose` during the exposure: the exposure split
  // among sub-poses at the middle of equal time slices, close enough that the core's images
  // overlap into a streak (ImageEffects::kMotionBlurStep_px of travel apart); the wide parts
  // need fewer.
  void drawMovingLed(std::size_t index, const RenderRequest& request, const Pose& end_pose, double exposure_s) {
    RenderRequest at = request;
    const auto pixelAt = [&](double fraction) -> std::optional<Eigen::Vector2d> {
      return camera.project(interpolatePose(request.pose, end_pose, fraction).toCamera(uuv.leds[index].position_m));
    };
    const std::optional<Eigen::Vector2d> first = pixelAt(0.0), middle = pixelAt(0.5), last = pixelAt(1.0);
    double travel_px = std::numeric_limits<double>::infinity();  // leaving the view: as fine as allowed
    if (first && middle && last) travel_px = (*middle - *first).norm() + (*last - *middle).norm();
    const auto stepsFor = [&](double step_px) {
      const double steps = std::ceil(travel_px / step_px);
      if (!(steps < ImageEffects::kMaxMotionBlurSteps)) return ImageEffects::kMaxMotionBlurSteps;  // also NaN
      return std::max(static_cast<int>(steps), 1);
    };
    const int core_steps = stepsFor(ImageEffects::kMotionBlurStep_px);
    const int wide_steps = std::min(core_steps, stepsFor(std::max(ImageEffects::kMotionBlurStep_px, 0.5 * kLensScatterGamma_px)));
    for (const auto& [steps, parts] : {std::pair{core_steps, kCorePart}, std::pair{wide_steps, kWidePart}}) {
      for (int k = 0; k < steps; ++k) {
        at.pose = interpolatePose(request.pose, end_pose, (k + 0.5) / steps);
        drawLed(index, at, exposure_s / steps, parts);
      }
    }
  }

  std::optional<std::string> requestProblem(const RenderRequest& request) const {
    if (auto why = camera.validate()) return "camera model: " + *why;
    if (auto why = uuv.validate()) return "UUV model: " + *why;
    if (!request.pose.isFinite()) return std::string("pose is not finite");
    if (request.end_pose && !request.end_pose->isFinite()) return std::string("end pose is not finite");
    if (auto why = request.conditions.validate(uuv.leds.size())) return "scene conditions: " + *why;
    if (!std::isfinite(request.exposure_us) || request.exposure_us < kMinExposure_us ||
        request.exposure_us > kMaxExposure_us) {
      return "exposure_us must be between 1 us and 2 s, got " + shortNumber(request.exposure_us);
    }
    if (!std::isfinite(request.gain_db) || request.gain_db < 0.0 || request.gain_db > kMaxGain_db) {
      return "gain_db must be between 0 and 24 dB, got " + shortNumber(request.gain_db);
    }
    return std::nullopt;
  }
};

SceneRenderer::SceneRenderer(CameraModel camera, UuvModel uuv) : impl_(std::make_unique<Impl>()) {
  impl_->camera = std::move(camera);
  impl_->uuv = std::move(uuv);
  impl_->updateCornerRadius();
}

SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

const CameraModel& SceneRenderer::camera() const { return impl_->camera; }
const UuvModel& SceneRenderer::uuv() const { return impl_->uuv; }

const ImageEffects& SceneRenderer::imageEffects() const { return impl_->effects; }

Status SceneRenderer::setImageEffects(const ImageEffects& effects) {
  if (auto why = effects.validate()) return Status::error("simulator: image effects: " + *why);
  simulator::FixedPatternSpec spec;
  if (effects.fixedPatterns()) {
    spec.width_px = impl_->camera.width_px;
    spec.height_px = impl_->camera.height_px;
    spec.prnu_fraction = effects.prnu_fraction;
    spec.dsnu_e = effects.dsnu_e;
    spec.hot_pixel_fraction = effects.hot_pixel_fraction;
    spec.hot_pixel_dark_current_e_per_s = effects.hot_pixel_dark_current_e_per_s;
    spec.camera_seed = effects.camera_seed;
  }
  // Drawn once per camera: a change of motion blur or edge blur alone keeps the patterns.
  if (!(spec == impl_->fixed_pattern.spec())) {
    try {
      impl_->fixed_pattern.build(spec);
    } catch (const std::exception& e) {  // e.g. no memory for a pattern this large
      impl_->fixed_pattern.build(simulator::FixedPatternSpec{});
      impl_->effects = ImageEffects{};
      return Status::error(std::string("simulator: image effects: cannot build the fixed patterns: ") + e.what());
    }
  }
  impl_->effects = effects;
  return Status::ok();
}

std::optional<std::string> SceneRenderer::problem() const {
  if (auto why = impl_->camera.validate()) return "camera model: " + *why;
  if (auto why = impl_->uuv.validate()) return "UUV model: " + *why;
  return std::nullopt;
}

std::vector<LedAppearance> SceneRenderer::appearance(const RenderRequest& request) const {
  std::vector<LedAppearance> result;
  result.reserve(impl_->uuv.leds.size());
  for (std::size_t i = 0; i < impl_->uuv.leds.size(); ++i) result.push_back(impl_->appearanceOf(i, request));
  return result;
}

GroundTruth SceneRenderer::groundTruth(const RenderRequest& request) const {
  GroundTruth truth;
  truth.pose = request.pose;
  const std::vector<LedAppearance> looks = appearance(request);
  for (std::size_t i = 0; i < looks.size(); ++i) {
    const LedAppearance& a = looks[i];
    LedTruth led;
    led.led_id = impl_->uuv.leds[i].id;
    led.pixel = a.in_front ? a.pixel : Eigen::Vector2d::Zero();
    led.visible = a.in_front && a.lit && a.emitting_towards_camera && a.occlusion_depth_m <= 0.0 &&
                  impl_->camera.contains(a.pixel);
    truth.leds.push_back(led);
  }
  return truth;
}

double SceneRenderer::backgroundRadiance_nit(const SceneConditions& conditions, double row_px) const {
  return simulator::backgroundRadiance_nit(conditions, impl_->elevationUp_rad(row_px));
}

double SceneRenderer::autoExposure_us(const RenderRequest& request, double peak_fraction) const {
  if (impl_->requestProblem(request)) return kMaxExposure_us;
  const double pixel_sr = impl_->pixelSolidAngle_sr();
  double brightest = 0.0;
  const bool colour = impl_->colour();
  for (int ch = colour ? 0 : -1; ch < (colour ? kColourChannels : 0); ++ch) {
    const double glare_fraction = request.conditions.veiling_glare.fraction;
    for (std::size_t i = 0; i < impl_->uuv.leds.size(); ++i) {
      const LedLight light = impl_->lightOf(i, request, ch);
      if (light.direct_e_per_s <= 0.0 || !impl_->camera.contains(light.appearance.pixel)) continue;
      const double core = light.direct_e_per_s * (1.0 - kLensScatterFraction - glare_fraction) *
                          centrePixelShare(light.core_sigma_px);
      const double lens = light.direct_e_per_s * kLensScatterFraction /
                          (std::numbers::pi * kLensScatterGamma_px * kLensScatterGamma_px);
      const double glow = light.glow_e_per_s / (std::numbers::pi * light.glow_gamma_px * light.glow_gamma_px);
      const double background = extendedSourceRate_e_per_s(
          backgroundRadiance_nit(request.conditions, light.appearance.pixel.y()), pixel_sr) * extendedChannelScale(ch);
      // In the units of the mono camera's electrons: a colour channel's white balance scales it.
      const double balance = ch >= 0 ? 1.0 / kColourFilterResponse[static_cast<std::size_t>(ch)] : 1.0;
      brightest = std::max(brightest, (core + lens + glow + background) * balance);
    }
  }
  if (!(brightest > 0.0)) return kMaxExposure_us;
  const int bits = readoutBits(request.conditions, impl_->camera);
  const double full_scale = static_cast<double>((1u << bits) - 1u);
  const double target_e = std::min(std::clamp(peak_fraction, 0.01, 1.0) * full_scale / dnPerElectron(bits, request.gain_db),
                                   kFullWell_e);
  const double exposure_us = std::round(target_e / brightest * 1e6);
  return std::clamp(exposure_us, kMinExposure_us, kMaxExposure_us);
}

Result<Frame> SceneRenderer::render(const RenderRequest& request) {
  if (auto why = impl_->requestProblem(request)) return Status::error("simulator: " + *why);
  const CameraModel& camera = impl_->camera;
  const SceneConditions& conditions = request.conditions;
  const double exposure_s = request.exposure_us * 1e-6;
  const double t_s = static_cast<double>(request.timestamp_ns) * 1e-9;
  const double pixel_sr = impl_->pixelSolidAngle_sr();
  const bool colour = impl_->colour();
  const int channels = colour ? kColourChannels : 1;
  const std::vector<double>& rates = impl_->backgroundRates(conditions);

  // The structures' radiance in B, G, R, water and veil included: it replaces the per-row
  // background of the open water.
  const bool structures = conditions.structures.enabled;
  if (structures) {
    impl_->structures.prepare(camera);
    std::vector<double> veil_nit(static_cast<std::size_t>(camera.height_px));
    for (int y = 0; y < camera.height_px; ++y) veil_nit[static_cast<std::size_t>(y)] = backgroundRadiance_nit(conditions, y);
    std::vector<ReflectionSpot> spots;
    const BrightStructures& s = conditions.structures;
    for (std::size_t i = 0; i < impl_->uuv.leds.size(); ++i) {
      const Led& led = impl_->uuv.leds[i];
      const LedAppearance look = impl_->appearanceOf(i, request);
      if (!look.lit || !(s.reflection_fraction > 0.0)) continue;
      // The share of the LED's light its housing spills onto the interior beside it, spread
      // over the spot as a diffuse (Lambertian) surface: L = M / pi.
      const double flux = ledFlux_lm(conditions.currentOf_ma(i)) * colourSignalFactor(led.colour) *
                          conditions.led_flux_scale * look.flash_share;
      ReflectionSpot spot;
      spot.centre_body_m = DockStructures::reflectionCentre_body_m(s, led.position_m);
      spot.radiance_nit = s.reflection_fraction * flux /
                          (std::numbers::pi * s.reflection_radius_m * s.reflection_radius_m) / std::numbers::pi;
      const ChannelValues share = ledChannelShare(led.colour);
      for (std::size_t k = 0; k < 3; ++k) spot.colour_bgr[k] = static_cast<float>(share[k] / kNeutralChannelShare[k]);
      spots.push_back(spot);
    }
    impl_->structures.render(request.pose, conditions, spots, veil_nit, channelAttenuation_per_m(conditions),
                             impl_->structure_radiance);
  }

  const bool moving = impl_->effects.motion_blur && request.end_pose && !samePose(*request.end_pose, request.pose);
  std::array<cv::Mat, kColourChannels> planes;
  for (int c = 0; c < channels; ++c) {
    const int ch = colour ? c : -1;
    const double scale = extendedChannelScale(ch);
    const double veil = colour ? conditions.water_colour.veil_colour_bgr[static_cast<std::size_t>(c)] : 1.0;
    ElectronImage& image = impl_->images[static_cast<std::size_t>(c)];
    impl_->target = &image;
    impl_->channel = ch;
    image.reset(camera.width_px, camera.height_px);
    std::vector<float>& base = image.rowBase();
    if (structures) {
      std::fill(base.begin(), base.end(), 0.0f);
      int x0 = 0, y0 = 0, x1 = camera.width_px, y1 = camera.height_px;
      image.claim(x0, y0, x1, y1);
      // Electrons per nit over the exposure, in this channel (the mono camera sees the
      // neutral-weighted sum of the three).
      const double per_nit = extendedSourceRate_e_per_s(1.0, pixel_sr) * exposure_s * scale;
      for (int y = 0; y < camera.height_px; ++y) {
        const cv::Vec3f* radiance = impl_->structure_radiance.ptr<cv::Vec3f>(y);
        float* row = image.addedRow(y);
        if (colour) {
          const auto k = static_cast<float>(per_nit);
          for (int x = 0; x < camera.width_px; ++x) row[x] += k * radiance[x][c];
        } else {
          const auto kb = static_cast<float>(per_nit * kNeutralChannelShare[0]);
          const auto kg = static_cast<float>(per_nit * kNeutralChannelShare[1]);
          const auto kr = static_cast<float>(per_nit * kNeutralChannelShare[2]);
          for (int x = 0; x < camera.width_px; ++x) row[x] += kb * radiance[x][0] + kg * radiance[x][1] + kr * radiance[x][2];
        }
      }
    } else if (colour) {
      for (std::size_t y = 0; y < rates.size(); ++y) base[y] = static_cast<float>(rates[y] * scale * veil * exposure_s);
    } else {
      for (std::size_t y = 0; y < rates.size(); ++y) base[y] = static_cast<float>(rates[y] * exposure_s);
    }

    // LEDs: the sharp core with the lens's scatter around it, and the water's forward-scatter glow.
    for (std::size_t i = 0; i < impl_->uuv.leds.size(); ++i) {
      if (moving) {
        impl_->drawMovingLed(i, request, *request.end_pose, exposure_s);
      } else {
        impl_->drawLed(i, request, exposure_s, kAllParts);
      }
    }

    for (const Distractor& distractor : conditions.distractors) {
      if (distractor.intensity_cd > 0.0) {
        impl_->drawLamp(distractor, conditions, t_s, exposure_s);
        continue;
      }
      if (const auto blob = distractorBlob(distractor, camera, conditions.attenuation_per_m, t_s)) {
        addGaussianBlob(image, blob->centre_px, blob->radius_px,
                        extendedSourceRate_e_per_s(blob->radiance_nit, pixel_sr) * scale * exposure_s);
      }
    }
    if (conditions.sun_glare && conditions.ambient_scale > 0.0) {
      const ImageBlob glare = sunGlareBlob(camera, conditions, backgroundRadiance_nit(conditions, 0.0));
      addGaussianBlob(image, glare.centre_px, glare.radius_px,
                      extendedSourceRate_e_per_s(glare.radiance_nit, pixel_sr) * scale * veil * exposure_s);
    }

    bloom(image, colour ? kColourBloomSpillFraction : kBloomSpillFraction);
    SensorReadout readout;
    readout.exposure_s = exposure_s;
    readout.gain_db = request.gain_db + (colour ? whiteBalanceGain_db(c) : 0.0);
    readout.bit_depth = readoutBits(conditions, camera);
    readout.noise = conditions.noise;
    readout.analogue_interlaced = conditions.analogue_interlaced;
    readout.noise_seed = colour ? streamSeed(request.seed, request.frame_index, kColourNoiseStream + static_cast<std::uint64_t>(c))
                                : streamSeed(request.seed, request.frame_index, kSensorNoiseStream);
    if (conditions.noise) {
      // The clutter pattern belongs to the water, not the frame: one pattern per seed, drifting.
      if (c == 0)
        impl_->clutter.prepare(camera.width_px, camera.height_px, camera.fx_px * kClutterPitch_rad,
                               streamSeed(request.seed, 0, kClutterStream), camera.fx_px * kClutterDrift_rad_per_s * t_s);
      readout.clutter = &impl_->clutter;
    }
    readout.fixed_pattern = &impl_->fixed_pattern;
    planes[static_cast<std::size_t>(c)] = readOut(image, readout);
  }
  impl_->target = &impl_->images[0];
  impl_->channel = -1;

  Frame frame;
  if (colour) {
    cv::merge(planes.data(), kColourChannels, frame.image);
  } else {
    frame.image = planes[0];
  }
  frame.sequence = request.frame_index;
  frame.timestamp_ns = request.timestamp_ns;
  frame.exposure_us = request.exposure_us;
  frame.gain_db = request.gain_db;
  frame.significant_bits = readoutBits(conditions, camera);
  frame.truth = std::make_shared<const GroundTruth>(groundTruth(request));
  return frame;
}

}  // namespace docksight::core
