#include "layout_assignment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <unordered_map>
#include <utility>

#include <Eigen/Cholesky>

#include "docksight/pose/led_visibility.hpp"
#include "docksight/pose/pose_consistency.hpp"
#include "docksight/pose/p3p.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/pose_refinement.hpp"
#include "docksight/pose/reprojection.hpp"
#include "docksight/units.hpp"

namespace docksight::plugins::geometry {

using namespace core;

namespace {

constexpr std::size_t kMaxCandidates = kMaxLayoutLeds * kMaxCandidatesPerLed;
constexpr int kNoLed = -1;
// The screen compares normalised coordinates against a pixel gate: distortion and the port
// change the local scale between the two, so the screen's gate is this much wider.
constexpr double kScreenSlack = 1.5;

struct Hypothesis final {
  Pose pose;
  std::array<std::int8_t, kMaxCandidates> led_of_detection{};  // kNoLed for a detection taken for no LED
  std::size_t matched = 0;
  std::size_t missed = 0;  // LEDs predicted visible without a detection
  double cost = std::numeric_limits<double>::infinity();
  double prior_cost = 0.0;  // the part of `cost` the prior adds
  double gate_px = 0.0;     // the matching gate at this pose
  // After refinement: the matched LEDs' chi-square at the pixel noise, and whether pixel noise
  // explains it (below its 99.9 % point).
  double fit_chi_square = std::numeric_limits<double>::infinity();
  bool fits_noise = false;

  // The assignment hashed (FNV-1a), for de-duplication.
  std::uint64_t key(std::size_t m) const {
    std::uint64_t k = 1469598103934665603ull;
    for (std::size_t i = 0; i < m; ++i) {
      k ^= static_cast<std::uint8_t>(led_of_detection[i] + 1);
      k *= 1099511628211ull;
    }
    return k;
  }
  // Four or more LEDs matched, none predicted visible left without a detection and every
  // candidate explained: another assignment could only match as well by a coincidence of
  // every point. (With a detection left over, a competitor that explains as many differently
  // may fit about as well: a reflection where a tilted vehicle's nose would be.)
  bool conclusive(std::size_t m) const {
    return std::isfinite(cost) && matched >= 4 && missed == 0 && matched == m;
  }
  // The prior's hypothesis settles a tracking frame when it matches four or more LEDs, misses
  // none and fits at the level of the pixel noise: a competitor would have to beat it by more
  // than the prior's cost of leaving the track.
  bool settles() const { return std::isfinite(cost) && matched >= 4 && missed == 0 && fits_noise; }
  // Amid clutter (most candidates unexplained) four points leave two degrees of freedom, which
  // chance fits among thousands of hypotheses pass; five or more LEDs at the noise level do not.
  bool standsOutOfClutter() const { return settles() && matched >= 5; }
};

// The image of `pose` under a layout symmetry: the pose that puts LED led_image[j] where
// `pose` puts LED j (camera = R' (S x + s) + t' = R x + t).
RigidTransform symmetricImage(const RigidTransform& pose, const LayoutSymmetry& symmetry) {
  RigidTransform image;
  image.rotation = pose.rotation * symmetry.motion.rotation.transpose();
  image.position_m = pose.position_m - image.rotation * symmetry.motion.position_m;
  return image;
}

RigidTransform rigidOf(const Pose& pose) { return RigidTransform{pose.rotation(), pose.position_m}; }

// Matches the candidate detections to the LEDs a pose predicts and scores the result (lower is
// better), in units of squared normalised residual: a matched LED costs (r / sigma)^2 with
// sigma = gate / gate_sigma, an unexplained detection or an LED predicted visible without a
// detection costs gate_sigma^2, as if it lay at the gate.
class HypothesisScorer final {
 public:
  // `normalised` are the pixels' normalised coordinates.
  HypothesisScorer(const UuvModel& uuv, const CameraModel& camera, const LedAssignmentOptions& options,
                   const std::vector<Eigen::Vector2d>& pixels, const std::vector<Eigen::Vector2d>& normalised,
                   const std::optional<Pose>& prior, const std::vector<Eigen::Vector2d>& seen_px)
      : uuv_(uuv), camera_(camera), options_(options), pixels_(pixels), normalised_(normalised), prior_(prior),
        seen_px_(seen_px), predicted_(uuv.leds.size()) {
    pairs_.reserve(uuv.leds.size() * pixels.size());
  }

  // Whether poses differ in anything but their matching: an attitude window, a preference for
  // a level attitude or a prior. Without any, a pose's symmetric images that keep visibility
  // cost exactly what it does.
  bool poseCostsMatter() const {
    return options_.max_roll_deg < 180.0 || options_.max_pitch_deg < 90.0 || options_.max_yaw_offset_deg < 180.0 ||
           options_.attitude_sigma_deg > 0.0 || (prior_ && options_.prior_tolerance > 0.0);
  }

  bool inAttitudeWindow(const Pose& pose) const {
    return std::abs(wrapAngle(pose.roll_rad)) <= degToRad(options_.max_roll_deg) &&
           std::abs(wrapAngle(pose.pitch_rad)) <= degToRad(options_.max_pitch_deg) &&
           std::abs(wrapAngle(pose.yaw_rad - std::numbers::pi - pose.bearing_rad())) <=
               degToRad(options_.max_yaw_offset_deg);
  }

  Hypothesis score(const Pose& pose, double gate_fraction) { return score(pose, pose.rotation(), gate_fraction); }

  // `rotation` is pose.rotation(), when the caller has it.
  Hypothesis score(const Pose& pose, const Eigen::Matrix3d& rotation, double gate_fraction) {
    Hypothesis h = match(pose, rotation, gate_fraction);
    addPoseCosts(h);
    return h;
  }

  // The hypothesis of a symmetric image of the pose `root` was matched at, when the symmetry
  // keeps visibility: the same detections on the relabelled LEDs, with the image's own
  // attitude and prior costs. `root` is a result of match(), without those costs.
  Hypothesis imageOf(const Hypothesis& root, const LayoutSymmetry& symmetry, const Pose& image_pose) const {
    Hypothesis h = root;
    h.pose = image_pose;
    for (std::size_t i = 0; i < pixels_.size(); ++i)
      if (h.led_of_detection[i] != kNoLed)
        h.led_of_detection[i] =
            static_cast<std::int8_t>(symmetry.led_image[static_cast<std::size_t>(h.led_of_detection[i])]);
    addPoseCosts(h);
    return h;
  }

  // The matching of the pose's predicted LEDs and its cost, without the attitude and prior terms.
  Hypothesis match(const Pose& pose, const Eigen::Matrix3d& rotation, double gate_fraction) {
    Hypothesis h;
    h.pose = pose;
    h.led_of_detection.fill(kNoLed);
    const std::size_t n = uuv_.leds.size();
    const std::size_t m = pixels_.size();
    const Eigen::Vector3d camera_in_body = rotation.transpose() * (-pose.position_m);
    double extent_px = 0.0;  // the layout's extent: the largest distance between predicted pixels
    for (std::size_t j = 0; j < n; ++j) {
      predicted_[j] = predictLed(rotation, pose.position_m, uuv_.leds[j], uuv_.hull, camera_, camera_in_body,
                                 options_.visibility_margin_m, options_.image_margin_px);
      if (!predicted_[j].pixel) continue;
      for (std::size_t k = 0; k < j; ++k)
        if (predicted_[k].pixel) extent_px = std::max(extent_px, (*predicted_[j].pixel - *predicted_[k].pixel).norm());
    }
    const double gate_px = std::max(options_.gate_sigma * options_.pixel_sigma_px, gate_fraction * extent_px);
    h.gate_px = gate_px;
    const double sigma_px = gate_px / options_.gate_sigma;
    const double outlier_cost = options_.gate_sigma * options_.gate_sigma;

    // Greedy one-to-one matching, nearest pairs first (the gate is small against the LEDs'
    // separation, so greedy and optimal agree whenever the hypothesis is right).
    pairs_.clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (predicted_[j].visibility == LedVisibility::Hidden || !predicted_[j].pixel) continue;
      for (std::size_t i = 0; i < m; ++i) {
        const double d = (pixels_[i] - *predicted_[j].pixel).norm();
        if (d <= gate_px) pairs_.push_back({d, i, j});
      }
    }
    std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) { return a.distance_px < b.distance_px; });
    std::array<bool, kMaxLayoutLeds> led_used{};
    double cost = 0.0;
    for (const Pair& pair : pairs_) {
      if (led_used[pair.led] || h.led_of_detection[pair.detection] != kNoLed) continue;
      led_used[pair.led] = true;
      h.led_of_detection[pair.detection] = static_cast<std::int8_t>(pair.led);
      ++h.matched;
      const double r = pair.distance_px / sigma_px;
      cost += r * r;
    }
    cost += outlier_cost * static_cast<double>(m - h.matched);
    for (std::size_t j = 0; j < n; ++j)
      if (predicted_[j].visibility == LedVisibility::Visible && !led_used[j] && !seenNear(*predicted_[j].pixel, gate_px))
        ++h.missed;
    cost += outlier_cost * static_cast<double>(h.missed);
    h.cost = cost;
    return h;
  }

  // Adds the soft attitude preference and the prior's cost to a matched hypothesis.
  void addPoseCosts(Hypothesis& h) const {
    const Pose& pose = h.pose;
    const double outlier_cost = options_.gate_sigma * options_.gate_sigma;
    double cost = h.cost;
    const double attitude_sigma = degToRad(options_.attitude_sigma_deg);
    if (attitude_sigma > 0.0) {
      const double roll = wrapAngle(pose.roll_rad) / attitude_sigma;
      const double pitch = wrapAngle(pose.pitch_rad) / attitude_sigma;
      cost += roll * roll + pitch * pitch;
    }
    if (prior_ && options_.prior_tolerance > 0.0) {
      const double d = poseDistance(pose, *prior_) / options_.prior_tolerance;
      h.prior_cost = std::min(d * d, outlier_cost);
      cost += h.prior_cost;
    }
    h.cost = cost;
  }

  // The maximum-likelihood pose of the hypothesis' matched LEDs and its chi-square; the
  // hypothesis' own pose (and no chi-square) when fewer than three are matched or the fit fails.
  struct Refit final {
    Pose pose;
    double chi_square = std::numeric_limits<double>::infinity();
    bool converged = false;
  };
  Refit refine(const Hypothesis& h) {
    // The observations' storage is kept between calls: a search refines hundreds of hypotheses.
    PoseObservations& observations = observations_;
    observations.led_index.clear();
    observations.body_m.clear();
    observations.pixel.clear();
    observations.normalised.clear();
    observations.sigma_px.clear();
    for (std::size_t i = 0; i < pixels_.size(); ++i) {
      if (h.led_of_detection[i] == kNoLed) continue;
      const auto led = static_cast<std::size_t>(h.led_of_detection[i]);
      observations.led_index.push_back(led);
      observations.body_m.push_back(uuv_.leds[led].position_m);
      observations.pixel.push_back(pixels_[i]);
      observations.normalised.push_back(normalised_[i]);
      observations.sigma_px.push_back(options_.pixel_sigma_px);
    }
    Refit refit;
    refit.pose = h.pose;
    if (observations.size() < 3) return refit;
    RefinementOptions refinement;
    refinement.max_iterations = 10;
    refinement.step_tolerance = 1e-8;
    refinement.estimate_covariance = false;
    const RefinementResult result = refinePose(camera_, observations, h.pose, refinement);
    if (!result.pose.isFinite()) return refit;
    refit.pose = result.pose;
    refit.chi_square = result.chi_square;
    refit.converged = result.converged;
    return refit;
  }

 private:
  struct Pair {
    double distance_px;
    std::size_t detection;
    std::size_t led;
  };

  const UuvModel& uuv_;
  const CameraModel& camera_;
  const LedAssignmentOptions& options_;
  const std::vector<Eigen::Vector2d>& pixels_;
  const std::vector<Eigen::Vector2d>& normalised_;
  // Whether one of the frame's other detections lies within `gate_px` of `pixel`.
  bool seenNear(const Eigen::Vector2d& pixel, double gate_px) const {
    const double gate2 = gate_px * gate_px;
    return std::any_of(seen_px_.begin(), seen_px_.end(),
                       [&](const Eigen::Vector2d& seen) { return (seen - pixel).squaredNorm() <= gate2; });
  }

  const std::optional<Pose>& prior_;
  const std::vector<Eigen::Vector2d>& seen_px_;
  std::vector<PredictedLed> predicted_;
  std::vector<Pair> pairs_;
  PoseObservations observations_;
};

// The cheap screen of a P3P pose: how many LEDs besides the seed triple land, in normalised
// coordinates, within a (wide) gate of a detection other than the seed's. An upper bound of
// what the full test can match: it ignores the hull and the image border.
class PoseScreen final {
 public:
  PoseScreen(const std::vector<Eigen::Vector3d>& leds_m, const std::vector<Eigen::Vector2d>& normalised,
             const CameraModel& camera, const LedAssignmentOptions& options)
      : leds_m_(leds_m), normalised_(normalised), projected_(leds_m.size()), in_front_(leds_m.size()) {
    const double focal_px = std::min(camera.fx_px, camera.fy_px);
    min_gate_ = kScreenSlack * options.gate_sigma * options.pixel_sigma_px / focal_px;
    gate_fraction_ = kScreenSlack * options.seed_gate_fraction;
  }

  std::size_t matches(const RigidTransform& pose, const std::array<std::size_t, 3>& seed_leds,
                      const std::array<std::size_t, 3>& seed_detections) {
    Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d high = -low;
    for (std::size_t j = 0; j < leds_m_.size(); ++j) {
      const Eigen::Vector3d c = pose.rotation * leds_m_[j] + pose.position_m;
      in_front_[j] = c.x() > 0.0;
      if (!in_front_[j]) continue;
      projected_[j] = Eigen::Vector2d(c.y() / c.x(), c.z() / c.x());
      low = low.cwiseMin(projected_[j]);
      high = high.cwiseMax(projected_[j]);
    }
    const double extent = (high - low).allFinite() ? (high - low).norm() : 0.0;
    const double gate = std::max(min_gate_, gate_fraction_ * extent);
    const double gate2 = gate * gate;
    std::size_t count = 3;
    for (std::size_t j = 0; j < leds_m_.size(); ++j) {
      if (!in_front_[j] || j == seed_leds[0] || j == seed_leds[1] || j == seed_leds[2]) continue;
      for (std::size_t i = 0; i < normalised_.size(); ++i) {
        if (i == seed_detections[0] || i == seed_detections[1] || i == seed_detections[2]) continue;
        if ((normalised_[i] - projected_[j]).squaredNorm() <= gate2) {
          ++count;
          break;
        }
      }
    }
    return count;
  }

 private:
  const std::vector<Eigen::Vector3d>& leds_m_;
  const std::vector<Eigen::Vector2d>& normalised_;
  std::vector<Eigen::Vector2d> projected_;
  std::vector<char> in_front_;
  double min_gate_ = 0.0;
  double gate_fraction_ = 0.0;
};

// A refined hypothesis' fit, linearised at its pose (the refinement's parametrisation): how
// much its chi-square, at the pixel noise, would grow if one LED's detection were replaced by
// another pixel and the pose refitted from there, to first order. At the optimum the
// residual r is orthogonal to the Jacobian's columns, so replacing LED L's pixel by one d
// further (in noise units) changes the refitted chi-square by -2 r_L . d + d^T P_L d, with P_L
// the LED's block of the residual projector I - J (J^T J)^-1 J^T.
class LocalRefit final {
 public:
  LocalRefit(const CameraModel& camera, const UuvModel& uuv, const std::vector<Eigen::Vector2d>& pixels,
             const Hypothesis& h, double sigma_px)
      : inverse_sigma_(1.0 / sigma_px) {
    const Eigen::Matrix3d rotation = h.pose.rotation();
    Matrix6d information = Matrix6d::Zero();
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      if (h.led_of_detection[i] == kNoLed) continue;
      const auto led = static_cast<std::size_t>(h.led_of_detection[i]);
      const Eigen::Vector3d turned = rotation * uuv.leds[led].position_m;
      Eigen::Vector2d predicted;
      Matrix23d jc;
      if (!projectWithJacobian(camera, h.pose.position_m + turned, predicted, &jc)) return;
      Eigen::Matrix3d skew;
      skew << 0.0, -turned.z(), turned.y(), turned.z(), 0.0, -turned.x(), -turned.y(), turned.x(), 0.0;
      Sighting& s = sightings_[led];
      s.jacobian.leftCols<3>() = jc * inverse_sigma_;
      s.jacobian.rightCols<3>() = -jc * skew * inverse_sigma_;
      s.residual = (predicted - pixels[i]) * inverse_sigma_;
      s.pixel = pixels[i];
      s.matched = true;
      information.noalias() += s.jacobian.transpose() * s.jacobian;
    }
    const Eigen::LDLT<Matrix6d> solver(information);
    if (solver.info() != Eigen::Success) return;
    inverse_information_ = solver.solve(Matrix6d::Identity());
    valid_ = inverse_information_.allFinite();
  }

  bool valid() const { return valid_; }

  // The chi-square's first-order growth when LED `led` (matched) is seen at `pixel` instead.
  double growth(std::size_t led, const Eigen::Vector2d& pixel) const {
    const Sighting& s = sightings_[led];
    if (!valid_ || !s.matched) return 0.0;
    const Eigen::Vector2d d = (pixel - s.pixel) * inverse_sigma_;
    const Eigen::Matrix2d projector =
        Eigen::Matrix2d::Identity() - s.jacobian * inverse_information_ * s.jacobian.transpose();
    return -2.0 * s.residual.dot(d) + d.dot(projector * d);
  }

 private:
  struct Sighting final {
    Matrix26d jacobian = Matrix26d::Zero();
    Eigen::Vector2d residual = Eigen::Vector2d::Zero();
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
    bool matched = false;
  };
  std::array<Sighting, kMaxLayoutLeds> sightings_{};
  Matrix6d inverse_information_ = Matrix6d::Zero();
  double inverse_sigma_;
  bool valid_ = false;
};

// The options with the model's attitude window applied: the tighter of each limit, and the
// stronger of the two level preferences.
LedAssignmentOptions withAttitudeWindow(LedAssignmentOptions o, const AttitudeWindow& window) {
  o.max_roll_deg = std::min(o.max_roll_deg, window.max_roll_deg);
  o.max_pitch_deg = std::min(o.max_pitch_deg, window.max_pitch_deg);
  o.max_yaw_offset_deg = std::min(o.max_yaw_offset_deg, window.max_yaw_offset_deg);
  if (window.level_sigma_deg > 0.0)
    o.attitude_sigma_deg =
        o.attitude_sigma_deg > 0.0 ? std::min(o.attitude_sigma_deg, window.level_sigma_deg) : window.level_sigma_deg;
  return o;
}

std::optional<std::string> optionsProblem(const LedAssignmentOptions& o) {
  if (!(o.pixel_sigma_px > 0.0)) return "pixel sigma must be positive";
  if (o.max_candidates < 3) return "at least three candidate detections must be considered";
  if (!(o.gate_sigma > 0.0)) return "gate sigma must be positive";
  if (!(o.gate_fraction >= 0.0) || !(o.seed_gate_fraction >= o.gate_fraction))
    return "gate fractions must be non-negative, the seed's no smaller than the final one";
  if (!(o.max_roll_deg >= 0.0) || !(o.max_pitch_deg >= 0.0) || !(o.max_yaw_offset_deg >= 0.0))
    return "attitude window limits must be non-negative";
  if (!(o.visibility_margin_m >= 0.0) || !(o.image_margin_px >= 0.0)) return "visibility margins must be non-negative";
  if (!(o.attitude_sigma_deg >= 0.0) || !(o.prior_tolerance >= 0.0))
    return "attitude sigma and prior tolerance must be non-negative";
  if (o.refined_hypotheses < 1) return "at least one hypothesis must be refined";
  if (!(o.symmetry_tolerance_m >= 0.0) || !(o.ambiguity_chi_square >= 0.0) || !(o.rival_chi_square >= 0.0))
    return "symmetry tolerance and ambiguity margins must be non-negative";
  return std::nullopt;
}

}  // namespace

Result<LayoutAssignment> identifyByLayout(const std::vector<Detection>& detections, const UuvModel& uuv,
                                          const LayoutAnalysis& layout, const CameraModel& camera,
                                          const LedAssignmentOptions& requested, const std::optional<Pose>& prior,
                                          const std::vector<Eigen::Vector2d>& seen_px) {
  const std::size_t n_leds = uuv.leds.size();
  if (n_leds < 3 || n_leds > kMaxLayoutLeds)
    return Status::error("LED assignment: the layout rule handles models of 3 to " + std::to_string(kMaxLayoutLeds) +
                         " LEDs, this one has " + std::to_string(n_leds));
  if (auto problem = optionsProblem(requested)) return Status::error("LED assignment: " + *problem);
  const LedAssignmentOptions options = withAttitudeWindow(requested, uuv.attitude);
  if (auto problem = optionsProblem(options)) return Status::error("LED assignment: the model's attitude window: " + *problem);
  if (!layout.describes(uuv, options.symmetry_tolerance_m))
    return Status::error("LED assignment: the layout analysis is of another model");
  if (auto problem = camera.validate()) return Status::error("LED assignment: " + *problem);
  if (prior && !prior->isFinite()) return Status::error("LED assignment: the prior pose is not finite");

  // The best detections (fused detections come best first).
  const std::size_t max_candidates =
      std::min({options.max_candidates, kMaxCandidatesPerLed * n_leds, kMaxCandidates});
  std::vector<Eigen::Vector2d> pq, pixels;
  for (const Detection& det : detections) {
    if (pq.size() == max_candidates) break;
    const Eigen::Vector2d pixel(det.centroid_px.x, det.centroid_px.y);
    if (!pixel.allFinite()) continue;
    const auto n = camera.normalised(pixel);
    if (!n || !n->allFinite()) continue;
    pq.push_back(*n);
    pixels.push_back(pixel);
  }
  const std::size_t m = pq.size();
  LayoutAssignment assignment;
  if (m < 3) return assignment;
  // The layout must explain most of the candidates (a few LED-like points picked out of a
  // field of clutter fit some pose by chance), unless it explains five or more LEDs at the
  // noise level and misses none it predicts visible (Hypothesis::standsOutOfClutter).
  const std::size_t most = std::max<std::size_t>(3, m / 2 + 1);

  HypothesisScorer scorer(uuv, camera, options, pixels, pq, prior, seen_px);
  const bool pose_costs_matter = scorer.poseCostsMatter();
  PoseScreen screen(layout.positions_m, pq, camera, options);
  // Refinement: fit every matched LED, match again with the tight gate, refit when the
  // matching changed.
  std::array<double, 2 * kMaxLayoutLeds> noise_limit{};  // by degrees of freedom, 0: not yet computed
  const auto fitsNoise = [&](const Hypothesis& h) {
    if (h.matched < 4 || !std::isfinite(h.fit_chi_square)) return false;
    const std::size_t dof = 2 * h.matched - 6;
    if (noise_limit[dof] == 0.0) noise_limit[dof] = chiSquareQuantile(0.999, static_cast<double>(dof));
    return h.fit_chi_square <= noise_limit[dof];
  };
  // A hypothesis left with fewer than `needed` LEDs after a pass cannot compete with the best
  // found: it is not refined further.
  const auto refineHypothesis = [&](Hypothesis h, std::size_t needed) {
    for (int pass = 0; pass < 3; ++pass) {
      const HypothesisScorer::Refit refit = scorer.refine(h);
      if (!scorer.inAttitudeWindow(refit.pose)) {
        h.cost = std::numeric_limits<double>::infinity();
        break;
      }
      Hypothesis next = scorer.score(refit.pose, options.gate_fraction);
      const bool same = next.key(m) == h.key(m);
      // The chi-square belongs to the matching it was fitted to.
      if (same) next.fit_chi_square = refit.chi_square;
      h = next;
      if ((same && refit.converged) || h.matched < needed) break;
    }
    h.fits_noise = fitsNoise(h);
    return h;
  };

  Hypothesis best;
  // Every refined hypothesis, for the runner-up: another assignment that costs about as much
  // as the winner makes the identification ambiguous.
  std::vector<Hypothesis> refined;
  // While tracking, the prior alone usually explains every LED.
  bool from_prior = false;
  if (prior && scorer.inAttitudeWindow(*prior)) {
    const Hypothesis seed = scorer.score(*prior, options.seed_gate_fraction);
    if (seed.matched >= 3) {
      best = refineHypothesis(seed, 0);
      refined.push_back(best);
      from_prior = best.settles();
    }
  }

  // Seeds: detection triples, best first (in colex order: every triple of the first k
  // candidates before any with candidate k + 1), on the seed LED triples and their symmetric
  // images, scored with the loose gate; of each triple's distinct assignments the best few are
  // refined.
  std::unordered_map<std::uint64_t, bool> refined_keys;
  std::unordered_map<std::uint64_t, Hypothesis> seeds;
  std::vector<Hypothesis> ranked;
  std::array<RigidTransform, 4> roots;
  const double outlier_cost = options.gate_sigma * options.gate_sigma;
  // A winner that fits at the noise level but leaves detections over is final only when no
  // single substitution comes within the rival margin of it (by default: does better; the
  // rivals' ambiguity flag below uses the same margin): one leftover detection taken
  // for one of its LEDs, the pose refitted (a reflection where a tilted vehicle's nose would be
  // is such a competitor).
  // Competitors that differ in two or more detections would need that many coincidences.
  std::uint64_t checked_key = 0;
  bool checked = false;
  const auto settledAmidClutter = [&](const Hypothesis& candidate) {
    if (!candidate.standsOutOfClutter()) return false;
    const Hypothesis winner = candidate;  // `candidate` is `best`, which a competitor may replace
    const std::uint64_t key = winner.key(m);
    if (checked && key == checked_key) return false;  // checked, and a competitor was found
    checked = true;
    checked_key = key;
    // A substitution whose local refit, to first order, fits worse than the winner by more
    // than an outlier's cost (in the scoring's units: the gate's sigma) cannot beat it; only
    // the others are refitted.
    const LocalRefit local(camera, uuv, pixels, winner, options.pixel_sigma_px);
    const double to_cost = std::pow(options.pixel_sigma_px * options.gate_sigma / winner.gate_px, 2);
    for (std::size_t u = 0; u < m; ++u) {
      if (winner.led_of_detection[u] != kNoLed) continue;
      for (std::size_t i = 0; i < m; ++i) {
        if (winner.led_of_detection[i] == kNoLed) continue;
        const auto led = static_cast<std::size_t>(winner.led_of_detection[i]);
        if (local.valid() && local.growth(led, pixels[u]) * to_cost > outlier_cost + options.rival_chi_square) continue;
        Hypothesis swapped = winner;
        swapped.led_of_detection[u] = winner.led_of_detection[i];
        swapped.led_of_detection[i] = kNoLed;
        const Hypothesis competitor = refineHypothesis(swapped, 0);
        if (!std::isfinite(competitor.cost) || competitor.key(m) == key) continue;
        refined.push_back(competitor);
        if (competitor.cost < best.cost) best = competitor;
        if (competitor.cost < winner.cost + options.rival_chi_square) return false;
      }
    }
    return true;
  };
  // Branch and bound: a hypothesis matching k detections costs at least an outlier for each of
  // the other m - k, so coming within the ambiguity margin of the best needs more than
  // m - (best + margin) / outlier.
  const auto neededToCompete = [&](std::size_t required) {
    if (!std::isfinite(best.cost)) return required;
    const double bound = static_cast<double>(m) - (best.cost + options.ambiguity_chi_square) / outlier_cost;
    return bound >= static_cast<double>(required) ? static_cast<std::size_t>(std::floor(bound)) + 1 : required;
  };
  // True when the search stopped at a conclusive or settled winner.
  const auto search = [&](std::size_t required) {
    for (std::size_t c = 2; c < m; ++c)
      for (std::size_t b = 1; b < c; ++b)
        for (std::size_t a = 0; a < b; ++a) {
          const std::size_t needed = neededToCompete(required);
          if (needed > n_leds) return false;
          const std::array<Eigen::Vector2d, 3> rays{pq[a], pq[b], pq[c]};
          seeds.clear();
          for (const auto& t : layout.seed_triples) {
            const std::array<Eigen::Vector3d, 3> body{layout.positions_m[t[0]], layout.positions_m[t[1]],
                                                      layout.positions_m[t[2]]};
            const std::size_t n_roots = enumerateP3P(rays, body, roots);
            for (std::size_t k = 0; k < n_roots; ++k) {
              // The screen is the same for every symmetric image: they put the same LEDs on
              // the same rays.
              if (screen.matches(roots[k], t, {a, b, c}) < needed) continue;
              // The root's matching, shared by the images whose symmetry keeps visibility.
              std::optional<Hypothesis> root;
              const auto rootMatching = [&]() -> const Hypothesis& {
                if (!root)
                  root = scorer.match(Pose::fromRotation(roots[k].rotation, roots[k].position_m), roots[k].rotation,
                                      options.seed_gate_fraction);
                return *root;
              };
              const auto offer = [&](const Hypothesis& h) {
                if (h.matched < needed) return;
                auto [it, inserted] = seeds.try_emplace(h.key(m), h);
                if (!inserted && h.cost < it->second.cost) it->second = h;
              };
              // The images whose symmetry keeps visibility share the root's matching and differ
              // only in their attitude and prior costs, so the cheapest stands for them all
              // (the winner's symmetric images are weighed against one another at the end).
              std::optional<Hypothesis> cheapest;
              for (std::size_t g = 0; g <= layout.symmetries.size(); ++g) {
                if (g > 0 && layout.symmetries[g - 1].keeps_visibility && !pose_costs_matter) continue;
                const RigidTransform rigid = g == 0 ? roots[k] : symmetricImage(roots[k], layout.symmetries[g - 1]);
                const Pose pose = Pose::fromRotation(rigid.rotation, rigid.position_m);
                if (!pose.isFinite() || !scorer.inAttitudeWindow(pose)) continue;
                if (g > 0 && !layout.symmetries[g - 1].keeps_visibility) {
                  offer(scorer.score(pose, rigid.rotation, options.seed_gate_fraction));
                  continue;
                }
                if (rootMatching().matched < needed) continue;
                Hypothesis h;
                if (g == 0) {
                  h = rootMatching();
                  scorer.addPoseCosts(h);
                } else {
                  h = scorer.imageOf(rootMatching(), layout.symmetries[g - 1], pose);
                }
                if (!cheapest || h.cost < cheapest->cost) cheapest = h;
              }
              if (cheapest) offer(*cheapest);
            }
          }
          ranked.clear();
          for (auto& [key, h] : seeds)
            if (!refined_keys.count(key)) ranked.push_back(h);
          const std::size_t keep = std::min(options.refined_hypotheses, ranked.size());
          std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(keep), ranked.end(),
                            [](const Hypothesis& x, const Hypothesis& y) { return x.cost < y.cost; });
          for (std::size_t r = 0; r < keep; ++r) {
            refined_keys[ranked[r].key(m)] = true;
            const std::size_t now_needed = neededToCompete(required);
            if (ranked[r].matched < now_needed) continue;
            const Hypothesis h = refineHypothesis(ranked[r], now_needed);
            refined.push_back(h);
            if (h.cost < best.cost) best = h;
          }
          if (best.conclusive(m) || settledAmidClutter(best)) return true;
        }
    return false;
  };
  // The fewest LEDs an answer can match (the test after the search): with eight or more
  // candidates, five. The search first looks for such answers; hypotheses of four LEDs then
  // matter only if one could cost less than the best found (making the frame doubtful), so
  // they are sought only when the best leaves room for that.
  const std::size_t answer_leds = std::min<std::size_t>(most, 5);
  if (!from_prior && n_leds >= 4 && m >= 4) {
    const std::size_t first = std::clamp<std::size_t>(answer_leds, 4, n_leds);
    const bool stopped = search(first);
    if (first > 4 && !stopped && neededToCompete(4) < first) search(4);
  }
  // Three-LED poses, when the best so far could lose to one: it costs more than the least a
  // three-LED pose can (an outlier for each other candidate), having missed an LED or fitted
  // badly. Among many candidates a three-LED winner is refused below, so that such a doubtful
  // four-LED pose gives no identification rather than a wrong one.
  // With six or more candidates no three-LED pose is an answer, so the search is only worth
  // its time against a best found already.
  if (!from_prior && !best.conclusive(m) && (most <= 3 || std::isfinite(best.cost)) &&
      !(best.cost <= outlier_cost * static_cast<double>(m - 3)))
    search(3);

  // Most of the candidates explained, or five or more LEDs at the noise level amid the clutter.
  if (!std::isfinite(best.cost) || (best.matched < most && !best.standsOutOfClutter())) return assignment;
  // Three points fit some pose whatever they are: without a prior, three LEDs are an answer
  // only when they explain every candidate (a blob left over says the frame holds clutter, of
  // which these three may be part).
  if (!prior && best.matched == 3 && m > 3) return assignment;

  // Another assignment costing within `margin` of the winner makes the identification
  // ambiguous; the same with the prior's cost left out, ambiguous without the prior.
  const auto flagIfAsGood = [&](const Hypothesis& other, double margin) {
    assignment.ambiguous = assignment.ambiguous || other.cost - best.cost < margin;
    assignment.ambiguous_without_prior = assignment.ambiguous_without_prior ||
                                         (other.cost - other.prior_cost) - (best.cost - best.prior_cost) < margin;
  };
  // The symmetric images of the winner put the same LEDs on the same pixels: the hull, the
  // attitude window and the prior may still prefer one; where nothing does, it is ambiguous.
  if (!layout.symmetries.empty()) {
    const Hypothesis found = best;
    std::vector<Hypothesis> images{found};
    for (const LayoutSymmetry& symmetry : layout.symmetries) {
      const RigidTransform rigid = symmetricImage(rigidOf(found.pose), symmetry);
      const Pose pose = Pose::fromRotation(rigid.rotation, rigid.position_m);
      if (!pose.isFinite() || !scorer.inAttitudeWindow(pose)) continue;
      const Hypothesis image = scorer.score(pose, options.gate_fraction);
      if (image.matched == found.matched) images.push_back(image);
    }
    for (const Hypothesis& image : images)
      if (image.cost < best.cost) best = image;
    for (const Hypothesis& image : images)
      if (image.key(m) != best.key(m)) flagIfAsGood(image, options.ambiguity_chi_square);
  }

  // The runner-up: the cheapest refined hypothesis with another assignment of four or more
  // LEDs. (Three-LED assignments always have near rivals, P3P roots and identities that differ
  // in LEDs no one sees; the solver's three-LED gate weighs those over time.)
  for (const Hypothesis& h : refined) {
    if (best.matched < 4 || h.matched < 4 || !std::isfinite(h.cost) || h.key(m) == best.key(m)) continue;
    flagIfAsGood(h, options.rival_chi_square);
  }

  assignment.pose = best.pose;
  for (std::size_t i = 0; i < m; ++i) {
    if (best.led_of_detection[i] == kNoLed) continue;
    Correspondence c;
    c.led_index = static_cast<std::size_t>(best.led_of_detection[i]);
    c.pixel = pixels[i];
    c.sigma_px = options.pixel_sigma_px;
    assignment.correspondences.push_back(c);
  }
  return assignment;
}

Result<std::vector<Correspondence>> assignLedsByLayout(const std::vector<Detection>& detections, const UuvModel& uuv,
                                                       const CameraModel& camera, const LedAssignmentOptions& options,
                                                       const std::optional<Pose>& prior) {
  auto layout = analyseLayout(uuv, options.symmetry_tolerance_m, kMaxLayoutLeds);
  if (!layout) return Status::error("LED assignment: " + layout.error());
  auto assignment = identifyByLayout(detections, uuv, layout.value(), camera, options, prior);
  if (!assignment) return Status::error(assignment.error());
  return std::move(assignment->correspondences);
}

}  // namespace docksight::plugins::geometry
