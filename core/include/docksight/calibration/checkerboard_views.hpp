#pragma once
// The frames a calibration reads: a sequence directory (frames.csv and frames/, as `simulate
// --scenario checkerboard` and `record` write them) or a folder of still images (PNG, TIFF;
// taken in name order), each searched for the board.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "docksight/calibration/checkerboard_calibration.hpp"
#include "docksight/calibration/checkerboard_pattern.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

struct CheckerboardFrames final {
  int width_px = 0;
  int height_px = 0;
  PixelFormat pixel_format = PixelFormat::Mono8;
  std::optional<CameraModel> camera;      // the sequence's camera.json, when it is a sequence
  std::size_t frames_read = 0;
  std::vector<CheckerboardView> views;    // the frames the board was found in
  std::vector<std::string> without_board; // names of the others
};

// Reads every frame of `directory` and finds the board in it. `progress` (optional) gets
// (frames done, frames total) and returns false to stop early. Fails on a directory that is
// neither kind, a frame that cannot be read or that differs in size from the first.
Result<CheckerboardFrames> findCheckerboards(const std::string& directory, const CheckerboardPattern& pattern,
                                             const std::function<bool(std::size_t, std::size_t)>& progress = {});

}  // namespace docksight::core
