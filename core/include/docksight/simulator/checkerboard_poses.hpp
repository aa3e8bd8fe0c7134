#pragma once
// Where a diver holds the calibration board: one pose per frame, drawn from a seed, so that
// the views together cover the whole field, its corners included. Frame k aims the board's
// centre at one of the nine cells of a 3 x 3 split of the image (the four corner cells first,
// then the centre, then the edges, repeating), at a random range and tilt; a draw whose board
// would not lie wholly inside the image (every inner corner, the outer squares and half the
// white border, with a small margin) or whose squares would be too small to find is drawn again, and after many
// misses the aim is pulled towards the image centre.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "docksight/calibration/checkerboard_pattern.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

struct CheckerboardPoseLimits final {
  double min_range_m = 0.4;     // board centre's distance along the optical axis
  double max_range_m = 2.0;
  double max_tilt_deg = 45.0;   // the board's face away from facing the camera
  double max_spin_deg = 20.0;   // rotation in the board's own plane
  double margin_fraction = 0.02;  // of the image width, kept clear at every side
  double min_square_px = 12.0;  // corner spacing below this defeats the corner finder
};

// `count` poses (board axes to camera axes). Fails when the limits are unusable or the board
// fits nowhere in the view within them.
Result<std::vector<Pose>> checkerboardPoses(const CameraModel& camera, const CheckerboardPattern& pattern,
                                            std::size_t count, std::uint64_t seed,
                                            const CheckerboardPoseLimits& limits = {});

}  // namespace docksight::core
