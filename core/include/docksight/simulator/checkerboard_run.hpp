#pragma once
// The checkerboard scenario: a diver holding a calibration board in front of the docking
// camera, rendered into a sequence directory for in-water calibration (`docksight-cli simulate
// --scenario checkerboard`). Besides the sequence's camera.json, uuv.json (the one given, so
// that any sequence reader opens it), frames/ and frames.csv it writes
//   board.json         the pattern (checkerboard_pattern.hpp)
//   board_truth.csv    frame, x_m, y_m, z_m, roll_deg, pitch_deg, yaw_deg (board axes to camera
//                      axes), then c<i>_u_px, c<i>_v_px for every inner corner i (row by row,
//                      column fastest): its true pixel, CameraModel::project of the corner.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "docksight/calibration/checkerboard_pattern.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/simulator/checkerboard_poses.hpp"
#include "docksight/simulator/simulation_run.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

inline constexpr std::size_t kDefaultCheckerboardFrames = 20;
// A diver's calibration dive: shallow harbour water under an overcast sky.
inline constexpr double kCheckerboardDepth_m = 3.0;
inline constexpr double kCheckerboardAttenuation_per_m = 0.2;

struct CheckerboardRunOptions final {
  CheckerboardPattern pattern;
  std::string out_directory;
  std::uint64_t seed = 1;            // poses and noise
  std::size_t frames = 0;            // 0: kDefaultCheckerboardFrames
  double frame_rate_hz = 1.0;        // a diver moves the board about once a second
  std::optional<double> exposure_us; // unset: each frame's own (the white squares at 70 %)
  double gain_db = 0.0;
  std::optional<double> depth_m;     // unset: kCheckerboardDepth_m
  bool noise = true;
  CheckerboardPoseLimits pose_limits;
  bool into_non_empty_directory = false;
};

// Renders and writes the scenario; `progress` as for runSimulation.
Result<SimulationRunSummary> runCheckerboardSimulation(
    const CheckerboardRunOptions& options, const CameraModel& camera, const UuvModel& uuv,
    const std::function<bool(std::size_t, std::size_t)>& progress = {});

// board_truth.csv's header for a pattern.
std::vector<std::string> boardTruthColumns(const CheckerboardPattern& pattern);

}  // namespace docksight::core
