#pragma once
// The "ground-truth" identifier: a frame's ground truth (Frame::truth, from a simulated or surveyed
// sequence) names the detections. Each LED the truth shows visible takes the detection nearest
// its true pixel within match_radius_px, nearest pairs first, one detection per LED. A detection
// within the radius of two visible LEDs (two blobs merged, or LEDs closer than the blur) names
// neither: its centroid belongs to both. A frame without truth is an error, so that a live
// source never runs on it unnoticed.
//
// What it is for: the report's Table 1 was measured with identification taken as solved (its
// section 6.3.1); `eval --identifier ground-truth` measures DockSight the same way, so that detection,
// model error and the solver are scored apart from the identifiers' mistakes.
#include <vector>

#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::plugins::truth {

struct TruthSettings final {
  double match_radius_px{};
  bool use_all_detections{};
};

const core::ParameterBinder<TruthSettings>& truthParameterBinder();

class TruthIdentifier final : public core::LedIdentifier {
 public:
  TruthIdentifier();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<std::vector<core::LedIdentity>> identify(const core::IdentifierInput& input) override;
  void reset() override {}

 private:
  TruthSettings settings_;
};

}  // namespace docksight::plugins::truth
