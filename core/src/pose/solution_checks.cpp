#include "docksight/pose/solution_checks.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "docksight/pose/reprojection.hpp"

namespace docksight::core {

namespace {

void reject(PoseSolution& solution, const std::string& why) {
  solution.valid = false;
  solution.message = solution.message.empty() ? why : why + "; " + solution.message;
}

}  // namespace

void acceptSolution(PoseSolution& solution, const CameraModel& camera, const PoseObservations& obs, MisfitModel model,
                    double max_rms_px) {
  const RigView view = viewAtOrigin(camera, obs);
  acceptRigSolution(solution, {&view, 1}, model, max_rms_px);
}

void acceptRigSolution(PoseSolution& solution, std::span<const RigView> views, MisfitModel model, double max_rms_px) {
  solution.n_leds = static_cast<int>(sightingCount(views));
  solution.valid = false;
  if (!solution.pose.isFinite()) return reject(solution, solution.solver_id + ": the pose is not finite");
  const Eigen::Matrix3d a = solution.pose.rotation();
  for (std::size_t v = 0; v < views.size(); ++v) {
    const PoseObservations& obs = *views[v].observations;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (!(views[v].toCamera(solution.pose.position_m + a * obs.body_m[i]).x() > 0.0))
        return reject(solution, solution.solver_id + ": the solution puts LED " + std::to_string(obs.led_index[i]) +
                                    " behind " + (views.size() == 1 ? std::string("the camera") : "camera " + std::to_string(v)));
    }
  }
  const auto full = rigReprojectionRms_px(views, solution.pose);
  solution.reprojection_rms_px = full ? *full : std::numeric_limits<double>::infinity();
  const auto misfit = model == MisfitModel::Full ? full : rigParaxialRms_px(views, solution.pose);
  if (!misfit) return reject(solution, solution.solver_id + ": an LED does not reproject through the camera");
  if (!(*misfit <= max_rms_px)) {
    std::ostringstream why;
    why << solution.solver_id << ": reprojection misfit " << *misfit << " px exceeds " << max_rms_px
        << " px (wrong identification, degenerate geometry or LEDs behind the camera)";
    return reject(solution, why.str());
  }
  if (!solution.covariance) {
    auto information = rigPoseInformation(views, solution.pose);
    if (information) {
      auto covariance = covarianceFromInformation(information.value());
      if (!covariance) return reject(solution, solution.solver_id + ": " + covariance.error());
      solution.covariance = covariance.value();
    }
  }
  solution.valid = true;
}

}  // namespace docksight::core
