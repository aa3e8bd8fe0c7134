#include "opencv_pnp_plugin.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "docksight/pose/homing.hpp"
#include "docksight/pose/p3p.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/pose_refinement.hpp"
#include "docksight/pose/solution_checks.hpp"
#include "docksight/pose/watt_lsq_pose.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::opencv_pnp {

namespace {

core::PoseSolution invalid(const std::string& why, int n_leds) {
  core::PoseSolution s;
  s.solver_id = kPluginId;
  s.message = why;
  s.n_leds = n_leds;
  return s;
}

int openCvFlag(PnpMethod method) {
  switch (method) {
    case PnpMethod::Sqpnp: return cv::SOLVEPNP_SQPNP;
    case PnpMethod::Epnp: return cv::SOLVEPNP_EPNP;
    case PnpMethod::Iterative: return cv::SOLVEPNP_ITERATIVE;
    case PnpMethod::Ap3p: return cv::SOLVEPNP_AP3P;
    case PnpMethod::Ippe: return cv::SOLVEPNP_IPPE;
  }
  return cv::SOLVEPNP_SQPNP;
}

// solvePnP on (P, Q); empty with the reason in `why` when OpenCV refuses or fails.
std::optional<core::Pose> runSolvePnP(const core::PoseObservations& obs, PnpMethod method,
                                      const std::optional<core::Pose>& guess, std::string& why) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    object.emplace_back(obs.body_m[i].x(), obs.body_m[i].y(), obs.body_m[i].z());
    image.emplace_back(obs.normalised[i].x(), obs.normalised[i].y());
  }
  const cv::Matx33d identity = cv::Matx33d::eye();
  cv::Mat rvec, tvec;
  bool use_guess = false;
  try {
    if (method == PnpMethod::Iterative) {
      // OpenCV's own initialisation for non-coplanar points needs six; seed it with the prior
      // or SQPnP instead.
      std::optional<core::Pose> seed = guess;
      if (!seed) {
        if (cv::solvePnP(object, image, identity, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_SQPNP)) {
          cv::Mat r;
          cv::Rodrigues(rvec, r);
          Eigen::Matrix3d re;
          Eigen::Vector3d te;
          cv::cv2eigen(r, re);
          cv::cv2eigen(tvec, te);
          seed = core::poseFromOpenCv(re, te);
        }
      }
      if (seed) {
        Eigen::Matrix3d r_cv;
        Eigen::Vector3d t_cv;
        core::poseToOpenCv(*seed, r_cv, t_cv);
        cv::Mat r_mat;
        cv::eigen2cv(r_cv, r_mat);
        cv::Rodrigues(r_mat, rvec);
        cv::eigen2cv(t_cv, tvec);
        use_guess = true;
      }
    }
    if (!cv::solvePnP(object, image, identity, cv::noArray(), rvec, tvec, use_guess, openCvFlag(method))) {
      why = "OpenCV solvePnP found no solution";
      return std::nullopt;
    }
  } catch (const cv::Exception& e) {
    why = std::string("OpenCV solvePnP refused the input: ") + e.what();
    return std::nullopt;
  }
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix3d re;
  Eigen::Vector3d te;
  cv::cv2eigen(r, re);
  cv::cv2eigen(tvec, te);
  if (!re.allFinite() || !te.allFinite()) {
    why = "OpenCV solvePnP returned a non-finite pose";
    return std::nullopt;
  }
  return core::poseFromOpenCv(re, te);
}

}  // namespace

const core::ParameterBinder<OpenCvPnpOptions>& openCvPnpParameterBinder() {
  using O = OpenCvPnpOptions;
  static const core::ParameterBinder<O> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"method", core::ParameterField<O>::choice(&O::method, {{"sqpnp", PnpMethod::Sqpnp},
                                                               {"epnp", PnpMethod::Epnp},
                                                               {"iterative", PnpMethod::Iterative},
                                                               {"ap3p", PnpMethod::Ap3p},
                                                               {"ippe", PnpMethod::Ippe}})},
       {"refine", &O::refine},
       {"max_reprojection_rms_px", &O::max_reprojection_rms_px},
       {"ambiguity_ratio", &O::ambiguity_ratio},
       {"homing_led", &O::homing_led_id}});
  return binder;
}

OpenCvPnpSolver::OpenCvPnpSolver() : options_(openCvPnpParameterBinder().defaults()) {}

core::Status OpenCvPnpSolver::setParameters(const core::ParameterSet& parameters) {
  return openCvPnpParameterBinder().update(parameters, options_, kPluginId);
}

core::Result<core::PoseSolution> OpenCvPnpSolver::solve(const core::SolverInput& input) {
  auto prepared = core::preparePoseObservations(input);
  if (!prepared) return prepared.status();
  const core::PoseObservations& obs = prepared.value();
  const core::CameraModel& camera = *input.camera;
  const int n = static_cast<int>(obs.size());
  if (obs.size() < 3) return core::solveHoming(camera, *input.uuv, obs, options_.homing_led_id, kPluginId);
  if (const core::Status geometry = core::checkPoseGeometry(obs); !geometry) return invalid(geometry.message(), n);
  const std::optional<core::Pose> prior =
      input.prior && input.prior->isFinite() ? input.prior : std::optional<core::Pose>{};

  core::PoseSolution solution;
  solution.solver_id = kPluginId;
  if (obs.size() == 3 || (options_.method == PnpMethod::Ap3p && obs.size() > 4)) {
    std::vector<core::Pose> candidates;
    if (obs.size() == 3) {
      candidates = core::enumerateP3P({obs.normalised[0], obs.normalised[1], obs.normalised[2]},
                                      {obs.body_m[0], obs.body_m[1], obs.body_m[2]});
      candidates = core::distinctPoses(candidates, 1e-4);
    } else {
      // AP3P takes exactly four points in OpenCV: with more, the best P3P solution of every
      // group of three, scored by all LEDs.
      const auto all = core::coldStartCandidates(obs, camera);
      if (!all.empty()) candidates.push_back(all.front());
    }
    if (candidates.empty()) return invalid(std::string(kPluginId) + ": no P3P solution with the LEDs in front of the camera", n);
    const core::CandidateChoice choice = core::chooseCandidate(candidates, prior, options_.ambiguity_ratio);
    solution.pose = candidates[choice.index];
    solution.ambiguous = choice.ambiguous;
    solution.message = choice.note;
  } else {
    std::string why;
    const auto pose = runSolvePnP(obs, options_.method, prior, why);
    if (!pose) return invalid(std::string(kPluginId) + ": " + why, n);
    solution.pose = *pose;
  }
  core::MisfitModel model = core::MisfitModel::Paraxial;
  if (options_.refine) {
    const core::RefinementResult refined = core::refinePose(camera, obs, solution.pose);
    if (refined.converged && refined.pose.isFinite()) {
      solution.pose = refined.pose;
      solution.covariance = refined.covariance;
      solution.iterations = refined.iterations;
      model = core::MisfitModel::Full;
    }
  }
  core::acceptSolution(solution, camera, obs, model, options_.max_reprojection_rms_px);
  return solution;
}

}  // namespace docksight::plugins::opencv_pnp
