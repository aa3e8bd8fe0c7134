#pragma once
// Three-LED poses: every P3P solution of a group of three LEDs, and the choice among several
// candidate poses with a prior (previous pose or prediction), flagging ambiguity.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "docksight/pose.hpp"

namespace docksight::core {

// Every pose that puts the three body points on the three (P, Q) rays in front of the camera
// (up to four). Empty for degenerate input (collinear points, coincident rays, non-finite
// values).
std::vector<Pose> enumerateP3P(const std::array<Eigen::Vector2d, 3>& normalised,
                               const std::array<Eigen::Vector3d, 3>& body_m);

// The same solutions written into `out` without allocating (for inner loops); returns how
// many there are (0 to 4): out[0] .. out[count - 1].
std::size_t enumerateP3P(const std::array<Eigen::Vector2d, 3>& normalised, const std::array<Eigen::Vector3d, 3>& body_m,
                         std::array<Pose, 4>& out);

// A body-to-camera transform as a matrix: camera point = rotation * body point + position_m.
struct RigidTransform final {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

// The same solutions before their conversion to Euler angles, for hypothesis searches that
// test thousands of them and convert only the few that survive.
std::size_t enumerateP3P(const std::array<Eigen::Vector2d, 3>& normalised, const std::array<Eigen::Vector3d, 3>& body_m,
                         std::array<RigidTransform, 4>& out);

// A scale-free distance between poses: the angle of the relative rotation (rad) plus the
// position difference as a fraction of the reference's range.
double poseDistance(const Pose& a, const Pose& reference);

struct CandidateChoice final {
  std::size_t index = 0;
  bool ambiguous = false;
  std::string note;
};

// With a prior: the candidate nearest it; ambiguous when the runner-up is less than
// `ambiguity_ratio` times as far. Without a prior: the most level candidate (smallest
// |roll| + |pitch|, a UUV's usual attitude), ambiguous whenever there are two or more.
// `candidates` must not be empty.
CandidateChoice chooseCandidate(const std::vector<Pose>& candidates, const std::optional<Pose>& prior,
                                double ambiguity_ratio);

// Drops candidates closer than `tolerance` (poseDistance) to an earlier one.
std::vector<Pose> distinctPoses(const std::vector<Pose>& candidates, double tolerance);

// OpenCV's camera axes are (x right, y down, z forward); ours are (xi forward, mu right,
// nu down). These convert an OpenCV (rvec, tvec) to a Pose and back.
Pose poseFromOpenCv(const Eigen::Matrix3d& rotation_cv, const Eigen::Vector3d& translation_cv);
void poseToOpenCv(const Pose& pose, Eigen::Matrix3d& rotation_cv, Eigen::Vector3d& translation_cv);

}  // namespace docksight::core
