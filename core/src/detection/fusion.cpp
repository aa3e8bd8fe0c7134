#include "docksight/detection/fusion.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::core {

const ParameterBinder<FusionParameters>& fusionParameterBinder() {
  using Declare = ParameterDeclarations<FusionParameters>;
  static const ParameterBinder<FusionParameters> binder({
      Declare::real("separation_px", &FusionParameters::separation_px, 6.0, 0.0, 500.0, "px",
                    "Candidates whose centroids are closer than this are one LED (rim and centre hits merge)"),
      Declare::real("min_certainty", &FusionParameters::min_certainty, 0.0, 0.0, 1.0, "",
                    "Candidates less certain than this are dropped before merging"),
      Declare::real("halo_merge_factor", &FusionParameters::halo_merge_factor, 1.5, 0.0, 10.0, "",
                    "Candidates closer to a more certain LED than this times the radius of the glow around its saturated core are that LED (the ring of gradient hits around a halo; 0: separation_px alone)"),
      Declare::flag("drop_bloom_fragments", &FusionParameters::drop_bloom_fragments, true,
                       "Saturated detections joined to a larger saturated one by an unbroken saturated run of its image column (a CCD's bloom streak cut into blobs) are dropped"),
  });
  return binder;
}

std::vector<Detection> fuseDetections(std::vector<Detection> candidates, const FusionParameters& parameters,
                                      double scale) {
  std::erase_if(candidates, [&](const Detection& d) {
    return !(d.certainty >= parameters.min_certainty) || !std::isfinite(d.centroid_px.x) ||
           !std::isfinite(d.centroid_px.y);
  });
  // Most certain first; among equals the larger blob (the centre hit rather than a rim arc).
  std::stable_sort(candidates.begin(), candidates.end(), [](const Detection& a, const Detection& b) {
    if (a.certainty != b.certainty) return a.certainty > b.certainty;
    return a.area_px > b.area_px;
  });
  std::vector<Detection> fused;
  fused.reserve(candidates.size());
  const double separation_px = parameters.separation_px * scale;
  for (Detection& candidate : candidates) {
    Detection* same_led = nullptr;
    for (Detection& kept : fused) {
      const cv::Point2d d = kept.centroid_px - candidate.centroid_px;
      const double reach_px = std::max(separation_px, parameters.halo_merge_factor * kept.halo_radius_px);
      if (d.x * d.x + d.y * d.y < reach_px * reach_px) {
        same_led = &kept;
        break;
      }
    }
    if (same_led == nullptr) {
      fused.push_back(std::move(candidate));
      continue;
    }
    for (const std::string& id : candidate.detectors) {
      if (std::find(same_led->detectors.begin(), same_led->detectors.end(), id) == same_led->detectors.end()) {
        same_led->detectors.push_back(id);
      }
    }
  }
  return fused;
}

}  // namespace docksight::core
