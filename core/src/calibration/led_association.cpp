#include "docksight/calibration/led_association.hpp"

#include <limits>

namespace docksight::core {

namespace {

// The LED's candidate in one frame: the nearest detection, or why there is none.
struct Candidate {
  enum class Kind { None, Ambiguous, Unprojected, Detection } kind = Kind::None;
  std::size_t detection = 0;
};

Candidate candidateFor(const CalibrationFrame& frame, const Eigen::Vector2d& predicted, double gate_px) {
  Candidate candidate;
  double nearest = std::numeric_limits<double>::infinity();
  int inside = 0;
  for (std::size_t d = 0; d < frame.detections_px.size(); ++d) {
    const double distance = (frame.detections_px[d] - predicted).norm();
    if (!(distance <= gate_px)) continue;
    ++inside;
    if (distance < nearest) {
      nearest = distance;
      candidate.detection = d;
    }
  }
  if (inside == 1) candidate.kind = Candidate::Kind::Detection;
  else if (inside > 1) candidate.kind = Candidate::Kind::Ambiguous;
  return candidate;
}

}  // namespace

LedAssociation associateLeds(const std::vector<CalibrationFrame>& frames, const CameraModel& camera,
                             const UuvModel& uuv, double gate_px) {
  LedAssociation association;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const CalibrationFrame& frame = frames[f];
    std::vector<Candidate> candidates(uuv.leds.size());
    std::vector<int> claims(frame.detections_px.size(), 0);
    for (std::size_t l = 0; l < uuv.leds.size() && l < frame.led_visible.size(); ++l) {
      if (!frame.led_visible[l]) continue;
      ++association.counts.visible;
      const auto predicted = camera.project(frame.truth_pose.toCamera(uuv.leds[l].position_m));
      if (!predicted) {
        candidates[l].kind = Candidate::Kind::Unprojected;
        continue;
      }
      candidates[l] = candidateFor(frame, *predicted, gate_px);
      if (candidates[l].kind == Candidate::Kind::Detection) ++claims[candidates[l].detection];
    }
    for (std::size_t l = 0; l < candidates.size(); ++l) {
      if (l >= frame.led_visible.size() || !frame.led_visible[l]) continue;
      switch (candidates[l].kind) {
        case Candidate::Kind::None: ++association.counts.no_detection; break;
        case Candidate::Kind::Ambiguous: ++association.counts.ambiguous; break;
        case Candidate::Kind::Unprojected: ++association.counts.not_projected; break;
        case Candidate::Kind::Detection:
          if (claims[candidates[l].detection] > 1) {
            ++association.counts.ambiguous;
          } else {
            ++association.counts.associated;
            association.observations.push_back({f, l, frame.detections_px[candidates[l].detection]});
          }
          break;
      }
    }
  }
  return association;
}

}  // namespace docksight::core
