#pragma once
// Solves the UUV's 6-DOF pose from identified LED pixels.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QtPlugin>

#include "docksight/camera_model.hpp"
#include "docksight/interfaces/plugin_context.hpp"
#include "docksight/parameters.hpp"
#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct SolverInput final {
  const CameraModel* camera = nullptr;
  const UuvModel* uuv = nullptr;
  std::vector<Correspondence> correspondences;
  std::optional<Pose> prior;  // previous solution or prediction; empty: cold start
};

// One camera of a rig with the LEDs it identified in this frame.
struct CameraSightings final {
  std::string camera_name;          // names the camera in messages
  const CameraModel* camera = nullptr;
  Pose mount;                       // the camera in the common frame (see pose/camera_rig.hpp)
  std::vector<Correspondence> correspondences;
};

// Every camera of a rig at one instant; the pose solved is the UUV's in the common frame.
struct MultiCameraSolverInput final {
  const UuvModel* uuv = nullptr;
  std::vector<CameraSightings> cameras;
  std::optional<Pose> prior;        // in the common frame; empty: cold start
};

class PoseSolver {
 public:
  virtual ~PoseSolver() = default;
  virtual Status setParameters(const ParameterSet& parameters) = 0;
  // A failure (too few LEDs, degenerate geometry, no convergence) is an error status or a
  // solution with valid = false and the reason; never a wrong pose marked valid.
  virtual Result<PoseSolution> solve(const SolverInput& input) = 0;
  // Solvers that fuse several cameras override both; a single-camera solver keeps these and
  // refuses a rig with a clear error rather than silently using one camera.
  virtual bool solvesMultiCamera() const { return false; }
  virtual Result<PoseSolution> solveMultiCamera(const MultiCameraSolverInput& /*input*/) {
    return Status::error("pose solver: this solver takes one camera; a camera rig needs a multi-camera solver");
  }
};

class PoseSolverFactory {
 public:
  virtual ~PoseSolverFactory() = default;
  virtual std::unique_ptr<PoseSolver> createSolver(const PluginContext& context) = 0;
};

}  // namespace docksight::core

#define DOCKSIGHT_POSE_SOLVER_IID "org.docksight.PoseSolver/1"
Q_DECLARE_INTERFACE(docksight::core::PoseSolverFactory, DOCKSIGHT_POSE_SOLVER_IID)
