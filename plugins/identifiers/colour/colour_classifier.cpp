#include "colour_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace docksight::plugins::colour {

namespace {

Eigen::Vector2d fromShares(double b, double g, double r) { return {std::log(b / g), std::log(r / g)}; }

}  // namespace

Eigen::Vector2d nominalLogChromaticity(core::LedColour colour) {
  switch (colour) {
    case core::LedColour::White: return Eigen::Vector2d::Zero();
    case core::LedColour::Blue: return fromShares(1.0, 0.3, 0.05);
    case core::LedColour::Green: return fromShares(0.15, 1.0, 0.1);
    case core::LedColour::Red: return fromShares(0.02, 0.08, 1.0);
  }
  return Eigen::Vector2d::Zero();
}

std::optional<Eigen::Vector2d> logChromaticity(const cv::Vec3d& bgr, double floor) {
  const double brightest = std::max({bgr[0], bgr[1], bgr[2]});
  if (!(brightest > 0.0)) return std::nullopt;
  const double least = std::max(floor * brightest, brightest * 1e-6);
  return fromShares(std::max(bgr[0], least), std::max(bgr[1], least), std::max(bgr[2], least));
}

Eigen::Vector2d floored(const Eigen::Vector2d& log_chromaticity, double floor) {
  return *logChromaticity(cv::Vec3d(std::exp(log_chromaticity.x()), 1.0, std::exp(log_chromaticity.y())), floor);
}

void ColourClassifier::configure(const ColourSettings& settings) {
  settings_ = settings;
  configured_tint_ = fromShares(settings.water_b, settings.water_g, settings.water_r);
  followed_ = false;
  setTint(configured_tint_);
}

void ColourClassifier::setPalette(const std::vector<core::LedColour>& colours) {
  model_colours_.clear();
  for (core::LedColour colour : colours)
    if (std::find(model_colours_.begin(), model_colours_.end(), colour) == model_colours_.end())
      model_colours_.push_back(colour);
  refuseAlike();
}

void ColourClassifier::setTint(const Eigen::Vector2d& tint) {
  tint_ = tint;
  refuseAlike();
}

Eigen::Vector2d ColourClassifier::expected(core::LedColour colour) const {
  return floored(nominalLogChromaticity(colour) + tint_, settings_.channel_floor);
}

void ColourClassifier::refuseAlike() {
  palette_.clear();
  refused_.clear();
  for (core::LedColour colour : model_colours_) {
    bool alike = false;
    for (core::LedColour other : model_colours_)
      alike = alike || (other != colour && (expected(colour) - expected(other)).norm() < settings_.min_separation);
    (alike ? refused_ : palette_).push_back(colour);
  }
}

std::optional<ColourMatch> ColourClassifier::classify(const cv::Vec3d& bgr) const {
  const auto observed = logChromaticity(bgr, settings_.channel_floor);
  const auto raw = logChromaticity(bgr);
  if (!observed || !raw || palette_.empty()) return std::nullopt;
  ColourMatch best;
  double best_distance = std::numeric_limits<double>::infinity();
  double next_distance = std::numeric_limits<double>::infinity();
  for (core::LedColour colour : palette_) {
    const double distance = (*observed - expected(colour)).norm();
    if (distance < best_distance) {
      next_distance = best_distance;
      best_distance = distance;
      best.colour = colour;
      best.offset = *raw - nominalLogChromaticity(colour);
    } else if (distance < next_distance) {
      next_distance = distance;
    }
  }
  // Refused colours still compete: a blob near one of them is not given its neighbour.
  for (core::LedColour colour : refused_) next_distance = std::min(next_distance, (*observed - expected(colour)).norm());
  best.distance = best_distance;
  best.margin = next_distance - best_distance;
  if (best_distance > settings_.max_distance || best.margin < settings_.min_margin) return std::nullopt;
  return best;
}

std::optional<Eigen::Vector2d> ColourClassifier::fitTint(const std::vector<Eigen::Vector2d>& observed, bool* ambiguous) const {
  if (ambiguous) *ambiguous = false;
  if (observed.size() < 2 || model_colours_.empty()) return std::nullopt;
  const double floor = settings_.channel_floor;
  std::vector<Eigen::Vector2d> seen;
  seen.reserve(observed.size());
  for (const Eigen::Vector2d& blob : observed) seen.push_back(floored(blob, floor));
  // The fit, and the best fit that puts as many blobs on colours with another tint: when the
  // two are equally good (two green blobs fit green, or both white), the frame fixes no tint.
  std::optional<Eigen::Vector2d> best;
  std::size_t best_inliers = 1;
  double best_spread = std::numeric_limits<double>::infinity();
  std::vector<std::pair<Eigen::Vector2d, std::pair<std::size_t, double>>> fits;  // tint, (inliers, spread)
  for (const Eigen::Vector2d& anchor : observed) {
    for (core::LedColour anchor_colour : model_colours_) {
      const Eigen::Vector2d tint = anchor - nominalLogChromaticity(anchor_colour);
      std::size_t inliers = 0;
      double spread = 0.0;
      Eigen::Vector2d tint_sum = Eigen::Vector2d::Zero();
      Eigen::Vector2d tint_count = Eigen::Vector2d::Zero();
      std::vector<core::LedColour> colours_used;
      for (std::size_t b = 0; b < seen.size(); ++b) {
        double nearest = std::numeric_limits<double>::infinity();
        core::LedColour nearest_colour = anchor_colour;
        for (core::LedColour colour : model_colours_) {
          const double d = (seen[b] - floored(nominalLogChromaticity(colour) + tint, floor)).norm();
          if (d < nearest) {
            nearest = d;
            nearest_colour = colour;
          }
        }
        if (nearest > settings_.max_distance) continue;
        ++inliers;
        if (std::find(colours_used.begin(), colours_used.end(), nearest_colour) == colours_used.end())
          colours_used.push_back(nearest_colour);
        spread += nearest * nearest;
        // Each axis of the tint from the blobs whose channels there are above the floor (a
        // floored one says only that the water took that channel away).
        const Eigen::Vector2d offset = observed[b] - nominalLogChromaticity(nearest_colour);
        for (int axis = 0; axis < 2; ++axis) {
          if (std::abs(seen[b][axis] - observed[b][axis]) > 1e-12) continue;
          tint_sum[axis] += offset[axis];
          tint_count[axis] += 1.0;
        }
      }
      // Two colours at least: one colour's blobs fit any colour equally well.
      if (colours_used.size() < 2) continue;
      // An axis no blob shows above the floor keeps the anchor's tint: the water has taken that
      // channel away from every blob, and every colour's expectation floors there too.
      Eigen::Vector2d fitted = tint;
      for (int axis = 0; axis < 2; ++axis)
        if (tint_count[axis] > 0.0) fitted[axis] = tint_sum[axis] / tint_count[axis];
      fits.push_back({fitted, {inliers, spread}});
      if (inliers > best_inliers || (inliers == best_inliers && spread < best_spread)) {
        best_inliers = inliers;
        best_spread = spread;
        best = fitted;
      }
    }
  }
  if (!best) return best;
  for (const auto& [tint, score] : fits)
    if (score.first == best_inliers && (tint - *best).norm() > settings_.max_distance) {
      if (ambiguous) *ambiguous = true;
      return std::nullopt;
    }
  return best;
}

void ColourClassifier::follow(const Eigen::Vector2d& fitted) {
  if (!followed_) {
    followed_ = true;
    setTint(fitted);
    return;
  }
  setTint(tint_ + std::clamp(settings_.learning_rate, 0.0, 1.0) * (fitted - tint_));
}

void ColourClassifier::reset() {
  followed_ = false;
  setTint(configured_tint_);
}

}  // namespace docksight::plugins::colour
