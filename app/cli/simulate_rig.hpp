#pragma once
// docksight-cli simulate --rig rig.json: one scenario rendered by every camera of a rig at the
// same instants into DIR/<camera name>/ (each a sequence of its own), the rig written to
// DIR/rig.json with each camera's model as that sequence's camera.json.
#include <map>
#include <string>
#include <vector>

#include "docksight/simulator/simulation_run.hpp"

namespace docksight::cli {

// `options` holds everything but the camera; `uuv_path` empty: the default configuration's;
// `covers` by rig camera name (a name the rig lacks is refused, exit code 2). Returns the
// process exit code.
int runRigSimulate(const core::SimulationRunOptions& options, const std::string& rig_path, const std::string& uuv_path,
                   const std::string& exposure_mode, const std::string& controller_config,
                   const std::map<std::string, std::vector<core::CoverInterval>>& covers);

// Camera k's noise seed in a rig run of seed N: N + k * kRigNoiseSeedStride (camera 0 renders
// the noise a single-camera run of seed N would).
inline constexpr std::uint64_t kRigNoiseSeedStride = 1000003;

}  // namespace docksight::cli
