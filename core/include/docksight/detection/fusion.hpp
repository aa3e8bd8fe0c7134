#pragma once
// Fusion of the detectors' candidates (ALGORITHMS section 4): candidates closer than a
// separation are the same LED (the gradient detector may hit the rim while the threshold
// detector hits the centre); the most certain one is kept and records every detector that
// found the LED; a candidate inside the glow around a more certain LED's saturated core is
// that LED too (the gradient detector's ring of hits around a halo); the result is sorted by certainty, highest first.
#include <vector>

#include "docksight/detection.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::core {

// Owner "fusion" in the configuration; its parameters are declared in fusion.cpp.
struct FusionParameters final {
  double separation_px{};  // centroids closer than this are one LED
  double min_certainty{};  // candidates below are dropped before merging
  double halo_merge_factor{};  // candidates within this times a kept one's halo radius are that LED
  bool drop_bloom_fragments{};  // dropBloomFragments after merging (the pipeline, which has the image)
};

const ParameterBinder<FusionParameters>& fusionParameterBinder();

// `scale`: sceneScale() of the camera; separation_px is stated at the reference camera.
std::vector<Detection> fuseDetections(std::vector<Detection> candidates,
                                      const FusionParameters& parameters, double scale = 1.0);

}  // namespace docksight::core
