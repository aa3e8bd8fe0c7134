#pragma once
// What the geometry identifier knows of a layout before it sees a frame: the LED triples that
// can seed a pose, and the layout's symmetries.
//
// A symmetry is a proper rigid motion of the body that carries every LED onto an LED (a ring
// turned by one LED's spacing, a cross-shaped tail rolled by 90 deg). Two assignments related by
// a symmetry put the same LEDs on the same pixels, so no image can tell them apart: only the
// hull, an attitude limit or a prior can, and where none does the identification is ambiguous.
// The search therefore seeds from one triple of each symmetry class (a ring of 8 needs 21 of
// its 336 ordered triples) and tries the symmetric images of what it finds.
#include <array>
#include <cstddef>
#include <vector>

#include "docksight/pose/p3p.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::plugins::geometry {

struct LayoutSymmetry final {
  std::vector<std::size_t> led_image;  // LED j is carried onto LED led_image[j]
  core::RigidTransform motion;         // body to body: motion * position(j) = position(led_image[j])
  // The motion also carries the hull onto itself and each LED's axis onto its image's (or there
  // is no hull to hide an LED): a symmetric image of a pose then predicts the same pixels and
  // the same visibility, LEDs relabelled, and only its attitude and prior costs differ.
  bool keeps_visibility = false;
};

struct LayoutAnalysis final {
  std::vector<Eigen::Vector3d> positions_m;            // the layout analysed
  std::vector<std::array<std::size_t, 3>> seed_triples;  // ordered, non-collinear, one per symmetry class
  std::vector<LayoutSymmetry> symmetries;              // every symmetry but the identity
  double symmetry_tolerance_m = 0.0;

  core::Hull hull;                                     // the hull it was analysed with
  std::vector<Eigen::Vector3d> directions;             // and each LED's axis
  // True when this analysis was made of `uuv`'s layout (positions, axes, hull) with this tolerance.
  bool describes(const core::UuvModel& uuv, double symmetry_tolerance_m) const;
};

// Error for fewer than three LEDs, more than `max_leds`, or every LED on one line. LEDs
// within `symmetry_tolerance_m` of a symmetric position count as symmetric (a surveyed ring
// is never exactly regular).
core::Result<LayoutAnalysis> analyseLayout(const core::UuvModel& uuv, double symmetry_tolerance_m,
                                           std::size_t max_leds);

}  // namespace docksight::plugins::geometry
