// The flat-port camera fitted to the corners by Levenberg-Marquardt. The unknowns are a few
// intrinsics shared by every view and six pose parameters per view; the normal equations are
// solved with the poses eliminated (the Schur complement), so each iteration costs the
// intrinsics' small system plus one 6 x 6 system per view, however many views there are.
// Derivatives are central differences of CameraModel::project itself, so the fit uses exactly
// the model DockSight tracks with (the exact Snell ray, not an approximation of it).
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "calibration_fits.hpp"

namespace docksight::core::calibration {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

constexpr int kMaxIterations = 200;
constexpr int kMaxDampingTries = 30;
constexpr double kInitialDamping = 1e-3;
// Stops when an accepted step lowers the cost by less than this share.
constexpr double kRelativeCostTolerance = 1e-12;
// A corner the trial camera cannot image at all.
constexpr double kUnprojectablePenalty_px = 1e3;
// Port distances the search starts from (m): the pinhole start says nothing about it, and a
// start near the truth avoids the shallow valley where range and port distance trade.
constexpr double kPortStarts_m[] = {0.0, 0.05, 0.15};

// The intrinsics in the order of the parameter vector.
struct IntrinsicLayout final {
  bool equal_focal = true;
  int size() const { return equal_focal ? 6 : 7; }
  // [f] or [fx, fy], then p0, q0, k1, k2, port distance.
  CameraModel camera(const Eigen::VectorXd& a, const CameraModel& base, double water_index) const {
    CameraModel camera = base;
    int i = 0;
    camera.fx_px = a(i++);
    camera.fy_px = equal_focal ? camera.fx_px : a(i++);
    camera.p0_px = a(i++);
    camera.q0_px = a(i++);
    BrownDistortion brown;
    brown.k[0] = a(i++);
    brown.k[1] = a(i++);
    camera.distortion = brown;
    camera.refraction = FlatPortRefraction{water_index, a(i++)};
    return camera;
  }
  std::vector<std::string> names() const {
    if (equal_focal) return {"focal_px", "p0_px", "q0_px", "k1", "k2", "port_distance_m"};
    return {"fx_px", "fy_px", "p0_px", "q0_px", "k1", "k2", "port_distance_m"};
  }
  // Finite-difference steps: small against each parameter's scale.
  double step(int index, double value) const {
    const int shifted = equal_focal ? index + 1 : index;  // 0 fx, 1 fy, 2 p0, 3 q0, 4 k1, 5 k2, 6 d
    const double floor = shifted <= 3 ? 1e-4 : 1e-7;
    return std::max(floor, 1e-6 * std::abs(value));
  }
};

struct Problem final {
  const std::vector<CheckerboardView>* views = nullptr;
  std::vector<Eigen::Vector3d> board_points;
  CameraModel base;
  double water_index = 1.33;
  IntrinsicLayout layout;
};

Eigen::Matrix3d rotationOf(const Vector6d& pose) {
  const Eigen::Vector3d axis_angle = pose.head<3>();
  const double angle = axis_angle.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, axis_angle / angle).toRotationMatrix();
}

// Residuals (fitted minus found) of one view, x then y per corner. False when a corner cannot
// be imaged (its residual is then the penalty).
bool viewResiduals(const Problem& problem, const CameraModel& camera, const Vector6d& pose, std::size_t view,
                   Eigen::Ref<Eigen::VectorXd> out) {
  const Eigen::Matrix3d rotation = rotationOf(pose);
  const Eigen::Vector3d translation = pose.tail<3>();
  const auto& corners = (*problem.views)[view].corners_px;
  bool all = true;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto pixel = camera.project(rotation * problem.board_points[i] + translation);
    if (pixel) {
      out.segment<2>(static_cast<Eigen::Index>(2 * i)) = *pixel - corners[i];
    } else {
      out.segment<2>(static_cast<Eigen::Index>(2 * i)).setConstant(kUnprojectablePenalty_px);
      all = false;
    }
  }
  return all;
}

struct State final {
  Eigen::VectorXd intrinsics;
  std::vector<Vector6d> poses;
};

// Sum of squared residuals; infinite when the camera is unusable or a corner cannot be imaged.
double costOf(const Problem& problem, const State& state) {
  const CameraModel camera = problem.layout.camera(state.intrinsics, problem.base, problem.water_index);
  if (camera.validate()) return std::numeric_limits<double>::infinity();
  double cost = 0.0;
  Eigen::VectorXd r(2 * static_cast<Eigen::Index>(problem.board_points.size()));
  for (std::size_t v = 0; v < state.poses.size(); ++v) {
    if (!viewResiduals(problem, camera, state.poses[v], v, r)) return std::numeric_limits<double>::infinity();
    cost += r.squaredNorm();
  }
  return cost;
}

// The normal equations' blocks at a state (J^T J split into intrinsics and per-view poses).
struct Normal final {
  Eigen::MatrixXd u;                 // intrinsics x intrinsics
  Eigen::VectorXd gu;                // intrinsics' gradient half (J^T r)
  std::vector<Eigen::MatrixXd> w;    // intrinsics x pose, per view
  std::vector<Matrix6d> v;           // pose x pose, per view
  std::vector<Vector6d> gv;
};

Normal normalEquations(const Problem& problem, const State& state) {
  const int na = problem.layout.size();
  const auto rows = 2 * static_cast<Eigen::Index>(problem.board_points.size());
  Normal normal;
  normal.u = Eigen::MatrixXd::Zero(na, na);
  normal.gu = Eigen::VectorXd::Zero(na);
  const CameraModel camera = problem.layout.camera(state.intrinsics, problem.base, problem.water_index);
  // Cameras with one intrinsic moved either way, shared by every view.
  std::vector<CameraModel> plus, minus;
  std::vector<double> steps;
  for (int j = 0; j < na; ++j) {
    const double h = problem.layout.step(j, state.intrinsics(j));
    Eigen::VectorXd a = state.intrinsics;
    a(j) += h;
    plus.push_back(problem.layout.camera(a, problem.base, problem.water_index));
    a(j) -= 2.0 * h;
    minus.push_back(problem.layout.camera(a, problem.base, problem.water_index));
    steps.push_back(h);
  }
  Eigen::VectorXd r(rows), rp(rows), rm(rows);
  Eigen::MatrixXd ja(rows, na);
  Eigen::Matrix<double, Eigen::Dynamic, 6> jp(rows, 6);
  for (std::size_t view = 0; view < state.poses.size(); ++view) {
    const Vector6d& pose = state.poses[view];
    viewResiduals(problem, camera, pose, view, r);
    for (int j = 0; j < na; ++j) {
      viewResiduals(problem, plus[static_cast<std::size_t>(j)], pose, view, rp);
      viewResiduals(problem, minus[static_cast<std::size_t>(j)], pose, view, rm);
      ja.col(j) = (rp - rm) / (2.0 * steps[static_cast<std::size_t>(j)]);
    }
    for (int j = 0; j < 6; ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(pose(j)));
      Vector6d moved = pose;
      moved(j) += h;
      viewResiduals(problem, camera, moved, view, rp);
      moved(j) -= 2.0 * h;
      viewResiduals(problem, camera, moved, view, rm);
      jp.col(j) = (rp - rm) / (2.0 * h);
    }
    normal.u += ja.transpose() * ja;
    normal.gu += ja.transpose() * r;
    normal.w.push_back(ja.transpose() * jp);
    normal.v.push_back(jp.transpose() * jp);
    normal.gv.push_back(jp.transpose() * r);
  }
  return normal;
}

// The Schur complement of the pose blocks with damping `lambda` (Marquardt: the diagonal scaled
// by 1 + lambda), and the intrinsics' right-hand side.
void reduced(const Normal& normal, double lambda, Eigen::MatrixXd& s, Eigen::VectorXd& b,
             std::vector<Matrix6d>& v_inverse) {
  s = normal.u;
  s.diagonal() *= 1.0 + lambda;
  s.diagonal().array() += 1e-12;
  b = -normal.gu;
  v_inverse.resize(normal.v.size());
  for (std::size_t k = 0; k < normal.v.size(); ++k) {
    Matrix6d v = normal.v[k];
    v.diagonal() *= 1.0 + lambda;
    v.diagonal().array() += 1e-12;
    v_inverse[k] = v.inverse();
    s -= normal.w[k] * v_inverse[k] * normal.w[k].transpose();
    b += normal.w[k] * v_inverse[k] * normal.gv[k];
  }
}

struct Solved final {
  State state;
  double cost = std::numeric_limits<double>::infinity();
  int iterations = 0;
};

Solved levenbergMarquardt(const Problem& problem, State state) {
  Solved solved;
  double cost = costOf(problem, state);
  double lambda = kInitialDamping;
  int iteration = 0;
  for (; iteration < kMaxIterations && std::isfinite(cost); ++iteration) {
    const Normal normal = normalEquations(problem, state);
    bool accepted = false;
    double new_cost = cost;
    for (int attempt = 0; attempt < kMaxDampingTries && !accepted; ++attempt) {
      Eigen::MatrixXd s;
      Eigen::VectorXd b;
      std::vector<Matrix6d> v_inverse;
      reduced(normal, lambda, s, b, v_inverse);
      const Eigen::VectorXd da = s.ldlt().solve(b);
      if (!da.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      State trial = state;
      trial.intrinsics += da;
      for (std::size_t k = 0; k < trial.poses.size(); ++k)
        trial.poses[k] += v_inverse[k] * (-normal.gv[k] - normal.w[k].transpose() * da);
      new_cost = costOf(problem, trial);
      if (new_cost < cost) {
        state = std::move(trial);
        accepted = true;
        lambda = std::max(lambda / 3.0, 1e-12);
      } else {
        lambda *= 4.0;
      }
    }
    if (!accepted) break;  // no step lowers the cost: a minimum
    const double drop = cost - new_cost;
    cost = new_cost;
    if (drop <= kRelativeCostTolerance * cost) break;
  }
  solved.state = std::move(state);
  solved.cost = cost;
  solved.iterations = iteration;
  return solved;
}

Vector6d poseVector(const Pose& pose) {
  const Eigen::AngleAxisd axis_angle(pose.rotation());
  Vector6d v;
  v.head<3>() = axis_angle.angle() * axis_angle.axis();
  v.tail<3>() = pose.position_m;
  return v;
}

}  // namespace

Result<CameraFit> fitRefractive(const std::vector<CheckerboardView>& views, const CheckerboardPattern& pattern,
                                const CameraFit& start, double water_index, bool equal_focal) {
  Problem problem;
  problem.views = &views;
  problem.board_points = pattern.corners_m();
  problem.base = start.camera;
  problem.base.distortion.reset();
  problem.water_index = water_index;
  problem.layout.equal_focal = equal_focal;

  State initial;
  initial.intrinsics.resize(problem.layout.size());
  {
    int i = 0;
    initial.intrinsics(i++) = equal_focal ? 0.5 * (start.camera.fx_px + start.camera.fy_px) : start.camera.fx_px;
    if (!equal_focal) initial.intrinsics(i++) = start.camera.fy_px;
    initial.intrinsics(i++) = start.camera.p0_px;
    initial.intrinsics(i++) = start.camera.q0_px;
    initial.intrinsics(i++) = 0.0;  // the pinhole's distortion mostly stands in for refraction
    initial.intrinsics(i++) = 0.0;
    initial.intrinsics(i++) = 0.0;
  }
  for (const Pose& pose : start.board_poses) initial.poses.push_back(poseVector(pose));

  Solved best;
  for (double port_m : kPortStarts_m) {
    State state = initial;
    state.intrinsics(problem.layout.size() - 1) = port_m;
    // The pinhole's poses put the board where a pinhole at the lens would see it; the port's
    // virtual centre lies about (n - 1) d behind the lens, so the board moves out by that.
    for (Vector6d& pose : state.poses) pose(3) -= (water_index - 1.0) * port_m;
    if (!std::isfinite(costOf(problem, state))) continue;
    Solved solved = levenbergMarquardt(problem, std::move(state));
    if (solved.cost < best.cost) best = std::move(solved);
  }
  if (!std::isfinite(best.cost)) return Status::error("the refractive fit found no camera that images every corner");

  CameraFit fit;
  fit.camera = problem.layout.camera(best.state.intrinsics, problem.base, water_index);
  if (auto why = fit.camera.validate()) return Status::error("the refractive fit gave an unusable camera: " + *why);
  fit.iterations = best.iterations;
  for (const Vector6d& pose : best.state.poses) fit.board_poses.push_back(Pose::fromRotation(rotationOf(pose), pose.tail<3>()));

  // Covariance of the intrinsics: sigma^2 times the inverse of the undamped Schur complement.
  const Normal normal = normalEquations(problem, best.state);
  Eigen::MatrixXd s;
  Eigen::VectorXd b;
  std::vector<Matrix6d> v_inverse;
  reduced(normal, 0.0, s, b, v_inverse);
  const auto observations = static_cast<double>(2 * problem.board_points.size() * views.size());
  const double unknowns = problem.layout.size() + 6.0 * static_cast<double>(views.size());
  const double variance = observations > unknowns ? best.cost / (observations - unknowns) : 0.0;
  const Eigen::MatrixXd covariance = variance * s.inverse();
  const std::vector<std::string> names = problem.layout.names();
  for (int j = 0; j < problem.layout.size(); ++j)
    fit.parameters.push_back({names[static_cast<std::size_t>(j)], best.state.intrinsics(j),
                              std::sqrt(std::max(0.0, covariance(j, j))), false});
  fit.parameters.push_back({"water_index", water_index, 0.0, true});
  fit.residuals = reprojectionResiduals(fit.camera, pattern, views, fit.board_poses, &fit.view_rms_px);
  return fit;
}

}  // namespace docksight::core::calibration
