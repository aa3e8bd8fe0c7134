#pragma once
// The multi-camera least squares (Annex B, ALGORITHMS section 8).
//
// A sighting of LED j (body point X) by camera i (mount rotation R, origin c in the common
// frame) at (P, Q) gives two equations linear in the common-frame position T and V, the rows
// of the common-frame attitude A laid end to end:
//     w . (T + A X - c) = 0,   w = R (P, -1, 0)  or  R (Q, 0, -1),
// that is w . T + (w (x) X) . V - w . c = 0. Each group of three sightings has six equations;
// the three whose T-parts K have the largest |det K| (20 choices) give T, which substituted
// into the other three, each multiplied by det K (weighting the group by its conditioning),
// leaves three rows b . V + d. All groups stack into S(chi) = |B V + d|^2, minimised over the
// Euler angles by the same Newton / restricted-step iteration as Annex A. The position is the
// |det K|-weighted mean of the groups' T.
//
// With one camera at the origin the largest |det K| is the report's largest |P21| or |Q21|
// and, ties broken the same way, the rows are Annex A's: both solvers then agree.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "docksight/pose/euler_least_squares.hpp"
#include "docksight/pose/rig_view.hpp"
#include "docksight/pose/watt_lsq_solver.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

class MultiCameraLsq final {
 public:
  explicit MultiCameraLsq(WattLsqOptions options = {}) : options_(options) {}

  // Builds the cost and the position map from every view's (P, Q) and body points. Error for
  // fewer than three sightings or when no group of three is usable.
  Status setObservations(std::span<const RigView> views);

  const EulerQuadraticCost& cost() const { return cost_; }
  // T = (Xi V + xi0) / sigma for the attitude at chi.
  Eigen::Vector3d position(const Eigen::Vector3d& chi) const;
  // Minimises S from `start` (roll, pitch, yaw); the pose is in the common frame.
  WattLsqResult solve(const Eigen::Vector3d& start) const;

  int groupCount() const { return groups_; }
  const WattLsqOptions& options() const { return options_; }

 private:
  WattLsqOptions options_;
  EulerQuadraticCost cost_;
  Eigen::Matrix<double, 3, 9> xi_ = Eigen::Matrix<double, 3, 9>::Zero();
  Eigen::Vector3d xi0_ = Eigen::Vector3d::Zero();
  double sigma_ = 0.0;
  int groups_ = 0;
  // The stacked rows [b d] (one column each), kept to avoid reallocating per frame.
  Eigen::Matrix<double, 10, Eigen::Dynamic> rows_;
  std::vector<Eigen::Vector3d> crosses_;  // w_a x w_b of every equation pair a < b
};

}  // namespace docksight::core
