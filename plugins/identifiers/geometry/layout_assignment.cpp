#include "layout_assignment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <unordered_map>

#include "docksight/pose/led_visibility.hpp"
#include "docksight/pose/p3p.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/pose_refinement.hpp"
#include "docksight/units.hpp"

namespace docksight::plugins::geometry {

using namespace core;

namespace {

constexpr std::size_t kMaxLeds = 8;
constexpr int kNoLed = -1;

struct Hypothesis final {
  Pose pose;
  std::array<int, kMaxLeds> led_of_detection{};  // kNoLed for a detection taken for no LED
  std::size_t matched = 0;
  std::size_t missed = 0;  // LEDs predicted visible without a detection
  double cost = std::numeric_limits<double>::infinity();

  // The assignment packed in 4 bits per detection, for de-duplication.
  std::uint64_t key(std::size_t m) const {
    std::uint64_t k = 0;
    for (std::size_t i = 0; i < m; ++i) k = (k << 4) | static_cast<std::uint64_t>(led_of_detection[i] + 1);
    return k;
  }
};

// Matches the candidate detections to the LEDs a pose predicts and scores the result (lower is
// better), in units of squared normalised residual: a matched LED costs (r / sigma)^2 with
// sigma = gate / gate_sigma, an unexplained detection or an LED predicted visible without a
// detection costs gate_sigma^2, as if it lay at the gate.
class HypothesisScorer final {
 public:
  HypothesisScorer(const UuvModel& uuv, const CameraModel& camera, const LedAssignmentOptions& options,
                   const std::vector<Eigen::Vector2d>& pixels, const std::optional<Pose>& prior)
      : uuv_(uuv), camera_(camera), options_(options), pixels_(pixels), prior_(prior) {}

  bool inAttitudeWindow(const Pose& pose) const {
    return std::abs(wrapAngle(pose.roll_rad)) <= degToRad(options_.max_roll_deg) &&
           std::abs(wrapAngle(pose.pitch_rad)) <= degToRad(options_.max_pitch_deg) &&
           std::abs(wrapAngle(pose.yaw_rad - std::numbers::pi - pose.bearing_rad())) <=
               degToRad(options_.max_yaw_offset_deg);
  }

  Hypothesis score(const Pose& pose, double gate_fraction) const {
    Hypothesis h;
    h.pose = pose;
    h.led_of_detection.fill(kNoLed);
    const std::size_t n = uuv_.leds.size();
    const std::size_t m = pixels_.size();
    const Eigen::Vector3d camera_in_body = cameraInBody_m(pose);
    std::array<PredictedLed, kMaxLeds> predicted;
    double extent_px = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      predicted[j] = predictLed(pose, uuv_.leds[j], uuv_.hull, camera_, camera_in_body, options_.visibility_margin_m,
                                options_.image_margin_px);
      if (!predicted[j].pixel) continue;
      for (std::size_t k = 0; k < j; ++k)
        if (predicted[k].pixel) extent_px = std::max(extent_px, (*predicted[j].pixel - *predicted[k].pixel).norm());
    }
    const double gate_px =
        std::max(options_.gate_sigma * options_.pixel_sigma_px, gate_fraction * extent_px);
    const double sigma_px = gate_px / options_.gate_sigma;
    const double outlier_cost = options_.gate_sigma * options_.gate_sigma;

    // Greedy one-to-one matching, nearest pairs first (the gate is small against the LEDs'
    // separation, so greedy and optimal agree whenever the hypothesis is right).
    struct Pair {
      double distance_px;
      std::size_t detection;
      std::size_t led;
    };
    std::array<Pair, kMaxLeds * kMaxLeds> pairs{};
    std::size_t n_pairs = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (predicted[j].visibility == LedVisibility::Hidden || !predicted[j].pixel) continue;
      for (std::size_t i = 0; i < m; ++i) {
        const double d = (pixels_[i] - *predicted[j].pixel).norm();
        if (d <= gate_px) pairs[n_pairs++] = {d, i, j};
      }
    }
    std::sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(n_pairs),
              [](const Pair& a, const Pair& b) { return a.distance_px < b.distance_px; });
    std::array<bool, kMaxLeds> led_used{};
    double cost = 0.0;
    for (std::size_t p = 0; p < n_pairs; ++p) {
      const Pair& pair = pairs[p];
      if (led_used[pair.led] || h.led_of_detection[pair.detection] != kNoLed) continue;
      led_used[pair.led] = true;
      h.led_of_detection[pair.detection] = static_cast<int>(pair.led);
      ++h.matched;
      const double r = pair.distance_px / sigma_px;
      cost += r * r;
    }
    cost += outlier_cost * static_cast<double>(m - h.matched);
    for (std::size_t j = 0; j < n; ++j)
      if (predicted[j].visibility == LedVisibility::Visible && !led_used[j]) ++h.missed;
    cost += outlier_cost * static_cast<double>(h.missed);

    const double attitude_sigma = degToRad(options_.attitude_sigma_deg);
    if (attitude_sigma > 0.0) {
      const double roll = wrapAngle(pose.roll_rad) / attitude_sigma;
      const double pitch = wrapAngle(pose.pitch_rad) / attitude_sigma;
      cost += roll * roll + pitch * pitch;
    }
    if (prior_ && options_.prior_tolerance > 0.0) {
      const double d = poseDistance(pose, *prior_) / options_.prior_tolerance;
      cost += std::min(d * d, outlier_cost);
    }
    h.cost = cost;
    return h;
  }

  // The maximum-likelihood pose of the hypothesis' matched LEDs; the hypothesis' own pose when
  // fewer than three are matched or the fit fails.
  Pose refine(const Hypothesis& h) const {
    PoseObservations observations;
    for (std::size_t i = 0; i < pixels_.size(); ++i) {
      if (h.led_of_detection[i] == kNoLed) continue;
      const auto normalised = camera_.normalised(pixels_[i]);
      if (!normalised) continue;
      const auto led = static_cast<std::size_t>(h.led_of_detection[i]);
      observations.led_index.push_back(led);
      observations.body_m.push_back(uuv_.leds[led].position_m);
      observations.pixel.push_back(pixels_[i]);
      observations.normalised.push_back(*normalised);
      observations.sigma_px.push_back(options_.pixel_sigma_px);
    }
    if (observations.size() < 3) return h.pose;
    RefinementOptions refinement;
    refinement.max_iterations = 10;
    refinement.step_tolerance = 1e-8;
    const RefinementResult result = refinePose(camera_, observations, h.pose, refinement);
    return result.pose.isFinite() ? result.pose : h.pose;
  }

 private:
  const UuvModel& uuv_;
  const CameraModel& camera_;
  const LedAssignmentOptions& options_;
  const std::vector<Eigen::Vector2d>& pixels_;
  const std::optional<Pose>& prior_;
};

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
  return std::nullopt;
}

}  // namespace

Result<std::vector<Correspondence>> assignLedsByLayout(const std::vector<Detection>& detections, const UuvModel& uuv,
                                                       const CameraModel& camera, const LedAssignmentOptions& options,
                                                       const std::optional<Pose>& prior) {
  const std::size_t n_leds = uuv.leds.size();
  if (n_leds < 3 || n_leds > kMaxLeds)
    return Status::error("LED assignment: the layout rule handles models of 3 to 8 LEDs, this one has " +
                         std::to_string(n_leds));
  if (auto problem = optionsProblem(options)) return Status::error("LED assignment: " + *problem);
  if (auto problem = camera.validate()) return Status::error("LED assignment: " + *problem);
  if (prior && !prior->isFinite()) return Status::error("LED assignment: the prior pose is not finite");

  // The best detections (fused detections come best first).
  const std::size_t max_candidates = std::min(options.max_candidates, kMaxLeds);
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
  if (m < 3) return std::vector<Correspondence>{};

  // Ordered LED triples whose body points span a plane (collinear ones fix no pose).
  std::vector<std::array<std::size_t, 3>> led_triples;
  for (std::size_t a = 0; a < n_leds; ++a)
    for (std::size_t b = 0; b < n_leds; ++b)
      for (std::size_t c = 0; c < n_leds; ++c) {
        if (a == b || b == c || a == c) continue;
        const Eigen::Vector3d ab = uuv.leds[b].position_m - uuv.leds[a].position_m;
        const Eigen::Vector3d ac = uuv.leds[c].position_m - uuv.leds[a].position_m;
        if (ab.cross(ac).norm() <= 1e-9 * std::max(ab.squaredNorm(), ac.squaredNorm())) continue;
        led_triples.push_back({a, b, c});
      }
  if (led_triples.empty()) return Status::error("LED assignment: the model's LEDs are collinear");

  const HypothesisScorer scorer(uuv, camera, options, pixels, prior);
  // Refinement: fit every matched LED, match again with the tight gate, refit when the
  // matching changed.
  const auto refineHypothesis = [&](Hypothesis h) {
    for (int pass = 0; pass < 3; ++pass) {
      const Pose refined = scorer.refine(h);
      if (!scorer.inAttitudeWindow(refined)) {
        h.cost = std::numeric_limits<double>::infinity();
        break;
      }
      const Hypothesis next = scorer.score(refined, options.gate_fraction);
      const bool same = next.key(m) == h.key(m);
      h = next;
      if (same && pass > 0) break;
    }
    return h;
  };

  // Seeds: every detection triple on every LED triple, scored with the loose gate; of each
  // triple's distinct assignments the best few are refined. The search stops early once a
  // refined hypothesis explains every candidate with four or more LEDs and misses no LED it
  // predicts visible: another assignment can then only fit worse.
  Hypothesis best;
  std::unordered_map<std::uint64_t, bool> refined_keys;
  std::unordered_map<std::uint64_t, Hypothesis> seeds;
  std::vector<Hypothesis> ranked;
  bool conclusive = false;
  std::array<Pose, 4> poses;
  for (std::size_t a = 0; a < m && !conclusive; ++a)
    for (std::size_t b = a + 1; b < m && !conclusive; ++b)
      for (std::size_t c = b + 1; c < m && !conclusive; ++c) {
        const std::array<Eigen::Vector2d, 3> rays{pq[a], pq[b], pq[c]};
        seeds.clear();
        for (const auto& t : led_triples) {
          const std::array<Eigen::Vector3d, 3> body{uuv.leds[t[0]].position_m, uuv.leds[t[1]].position_m,
                                                    uuv.leds[t[2]].position_m};
          const std::size_t n_poses = enumerateP3P(rays, body, poses);
          for (std::size_t k = 0; k < n_poses; ++k) {
            const Pose& pose = poses[k];
            if (!scorer.inAttitudeWindow(pose)) continue;
            Hypothesis h = scorer.score(pose, options.seed_gate_fraction);
            if (h.matched < 3) continue;
            auto [it, inserted] = seeds.try_emplace(h.key(m), h);
            if (!inserted && h.cost < it->second.cost) it->second = h;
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
          const Hypothesis h = refineHypothesis(ranked[r]);
          if (h.cost < best.cost) best = h;
        }
        conclusive = std::isfinite(best.cost) && best.matched >= 4 && best.matched == m && best.missed == 0;
      }

  // The layout must explain most of the candidates: a few LED-like points picked out of a
  // field of clutter fit some pose by chance.
  if (std::isfinite(best.cost) && 2 * best.matched < m + 1) return std::vector<Correspondence>{};

  std::vector<Correspondence> correspondences;
  if (!std::isfinite(best.cost)) return correspondences;
  for (std::size_t i = 0; i < m; ++i) {
    if (best.led_of_detection[i] == kNoLed) continue;
    Correspondence c;
    c.led_index = static_cast<std::size_t>(best.led_of_detection[i]);
    c.pixel = pixels[i];
    c.sigma_px = options.pixel_sigma_px;
    correspondences.push_back(c);
  }
  return correspondences;
}

}  // namespace docksight::plugins::geometry
