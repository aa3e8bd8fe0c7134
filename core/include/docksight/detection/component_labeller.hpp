#pragma once
// 8-connected components of a binary image, numbered as cv::connectedComponents numbers them,
// with each component's bounds, area and pixel sums. BlobFinder's windows are small and mostly
// empty, where OpenCV's setup per call (about 20 us with statistics) costs more than the
// labelling itself.
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/detection/pixel_runs.hpp"

namespace docksight::core {

class ComponentLabeller final {
 public:
  // One component (image coordinates of the labelled image).
  struct Component {
    int left = 0, top = 0, right = 0, bottom = 0;  // inclusive bounds
    int area = 0;
    long long sum_x = 0, sum_y = 0;
    long long first_block = 0;  // first 2 x 2 block in raster order: the numbering order
  };

  // Labels `binary` (CV_8UC1, non-zero: foreground). Returns the label count, background
  // (label 0) included.
  int label(const cv::Mat& binary);
  // CV_32SC1 of the binary image's size: 0 background, 1.. components.
  const cv::Mat& labels() const { return labels_; }
  // By label; [0] is the background.
  const std::vector<Component>& components() const { return components_; }

 private:
  void renumberInBlockOrder();

  // Reused between calls so that labelling allocates (almost) nothing.
  cv::Mat labels_;
  std::vector<Component> components_;
  PixelRuns runs_;  // the foreground, labelled by runs
  std::vector<int> component_of_run_;
  std::vector<Component> sorted_;
  std::vector<int> order_;
  std::vector<int> renumber_;
};

}  // namespace docksight::core
