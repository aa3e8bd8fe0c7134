#pragma once
// Which of the model's LED colours a blob shows, in log-chromaticity: (ln B/G, ln R/G) of its
// background-subtracted mean colour. Brightness drops out, and the water's colour, which
// attenuates each channel by its own factor, moves every colour by one and the same offset;
// the classifier keeps that offset (the water's tint), from a calibration and followed online.
// The tint is fitted to each frame's blobs together: the offset that puts the most of them on
// the model's colours (each blob and colour tried as the anchor), so that it needs neither a
// prior nor a white LED, and a far approach's strong tint (red gone, white seen green-blue) is
// found from the first frame. A channel weaker than channel_floor of a colour's brightest is
// noise, not colour: it is raised to that floor in the blob's measurement and in each colour's
// expectation after the tint alike, so that a red channel the water has taken away does not
// decide. A blob is given the nearest colour when it lies within max_distance of it and the
// next colour is at least min_margin further; colours whose expectations after the tint lie
// within min_separation of each other (the water has made them alike) are not given.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/matx.hpp>

#include "docksight/uuv_model.hpp"

namespace docksight::plugins::colour {

struct ColourSettings final {
  // The water's transmission per channel relative to the others at the working range (a
  // calibration, or a white LED seen there); 1, 1, 1: clear water.
  double water_b{};
  double water_g{};
  double water_r{};
  bool learn_water{};         // fit the tint to each frame's blobs and follow it
  double learning_rate{};     // share of a frame's fitted tint taken in
  double max_distance{};      // log-chromaticity units
  double min_margin{};
  double min_separation{};
  double channel_floor{};     // share of the brightest channel below which a channel is noise
};

// What a camera's balanced channels see of each LED colour in clear water, as (ln B/G, ln R/G):
// a phosphor white is neutral, a blue (470 nm) or green (525 nm) or red (625 nm) emitter puts
// most of its light in its own channel and a little in the neighbouring ones.
Eigen::Vector2d nominalLogChromaticity(core::LedColour colour);

// (ln B/G, ln R/G) of a colour, each channel raised to at least `floor` of the brightest;
// empty when no channel is positive.
std::optional<Eigen::Vector2d> logChromaticity(const cv::Vec3d& bgr, double floor = 0.0);
// A log-chromaticity with its channels raised to at least `floor` of the brightest.
Eigen::Vector2d floored(const Eigen::Vector2d& log_chromaticity, double floor);

struct ColourMatch final {
  core::LedColour colour = core::LedColour::White;
  double distance = 0.0;  // to the colour, after the tint
  double margin = 0.0;    // how much further the next colour is
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // observed minus nominal
};

class ColourClassifier final {
 public:
  void configure(const ColourSettings& settings);
  // The model's colours; those too alike after the tint are refused (recomputed with the tint).
  void setPalette(const std::vector<core::LedColour>& colours);
  // Where `colour` is expected after the tint, floored.
  Eigen::Vector2d expected(core::LedColour colour) const;
  const std::vector<core::LedColour>& palette() const { return palette_; }
  const std::vector<core::LedColour>& refused() const { return refused_; }

  std::optional<ColourMatch> classify(const cv::Vec3d& bgr) const;
  // The tint that puts the most of `observed` (log-chromaticities) within max_distance of the
  // model's colours (two colours at least), least spread among those; empty for fewer than two
  // blobs, when no tint puts two on colours, and when another tint does as well (`ambiguous`
  // set: the water has made the frame's colours alike, e.g. a white LED and a blue one once
  // red is gone and the green fins sit on the floor).
  std::optional<Eigen::Vector2d> fitTint(const std::vector<Eigen::Vector2d>& observed, bool* ambiguous = nullptr) const;
  // Moves the tint towards a fitted one by learning_rate (to it, on the first fit after a reset).
  void follow(const Eigen::Vector2d& fitted);
  void setTint(const Eigen::Vector2d& tint);
  Eigen::Vector2d tint() const { return tint_; }
  bool hasFollowed() const { return followed_; }  // a fitted tint was followed since the reset
  void reset();  // back to the configured tint

 private:
  ColourSettings settings_;
  Eigen::Vector2d configured_tint_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d tint_ = Eigen::Vector2d::Zero();
  bool followed_ = false;  // a fit was followed since the last reset
  void refuseAlike();

  std::vector<core::LedColour> model_colours_;  // distinct
  std::vector<core::LedColour> palette_;
  std::vector<core::LedColour> refused_;
};

}  // namespace docksight::plugins::colour
