#pragma once
// The UUV's motion during one exposure, for motion blur (ImageEffects::motion_blur): poses
// between two poses, and where a scenario's UUV is when an exposure that starts at one of its
// samples ends.
//
//     request.pose = sample->pose;
//     request.end_pose = exposureEndPose(*scenario, index, request.exposure_us);
#include <cstddef>
#include <optional>

#include "docksight/pose.hpp"
#include "docksight/simulator/scenario.hpp"

namespace docksight::core {

// The pose `fraction` of the way from `from` to `to`: position along the straight line,
// attitude turned about the fixed axis of the shortest rotation between the two. A fraction
// above 1 carries the same motion on (extrapolation).
Pose interpolatePose(const Pose& from, const Pose& to, double fraction);

// The pose at the end of an exposure of `exposure_us` starting at sample `index`: the way to
// the next sample, by exposure / frame period (beyond it for an exposure longer than the
// period); after the last sample, the motion from the one before carried on. Empty when the
// scenario's samples are still poses (Scenario::movesBetweenSamples), when there is no such
// sample or no neighbour, or when the timestamps do not increase.
std::optional<Pose> exposureEndPose(const Scenario& scenario, std::size_t index, double exposure_us);

}  // namespace docksight::core
