#include "docksight/detection/component_labeller.hpp"

#include <algorithm>
#include <cstdint>

namespace docksight::core {

// 8-connected components of a binary image (non-zero: foreground), numbered from 1 in the order
// cv::connectedComponents numbers them: by the first 2 x 2 block (blocks in raster order, rows
// paired from the top) holding a pixel of the component. Two components never share a block,
// so the order is strict. Labelled by runs (maximal horizontal stretches of foreground),
// joined where runs of adjacent rows touch: an LED's halo or a gradient ring is a few dozen
// runs of many pixels each, where a pixel-by-pixel flood fill spends its time on its stack.
int ComponentLabeller::label(const cv::Mat& binary) {
  labels_.create(binary.size(), CV_32SC1);
  labels_.setTo(0);
  components_.clear();
  components_.emplace_back();  // label 0: background
  runs_.reset(binary.rows);
  for (int y = 0; y < binary.rows; ++y) runs_.addRow(y, binary.ptr<std::uint8_t>(y), binary.cols);
  runs_.join();
  const std::vector<PixelRuns::Run>& runs = runs_.runs();

  // Each root is its component's first run in raster order: components are numbered as the
  // pixel order finds them, then measured run by run.
  const int block_cols = (binary.cols + 1) / 2;
  bool in_block_order = true;
  long long last_block = -1;
  component_of_run_.resize(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PixelRuns::Run& run = runs[i];
    const int root = runs_.root(static_cast<int>(i));
    int label = 0;
    if (root == static_cast<int>(i)) {
      label = static_cast<int>(components_.size());
      Component c;
      c.left = run.begin;
      c.right = run.end - 1;
      c.top = c.bottom = run.y;
      c.first_block = static_cast<long long>(run.y / 2) * block_cols + run.begin / 2;
      components_.push_back(c);
    } else {
      label = component_of_run_[static_cast<std::size_t>(root)];
    }
    component_of_run_[i] = label;
    Component& c = components_[static_cast<std::size_t>(label)];
    const long long length = run.end - run.begin;
    c.area += static_cast<int>(length);
    c.sum_x += length * (run.begin + run.end - 1) / 2;  // begin + ... + (end - 1)
    c.sum_y += length * run.y;
    c.left = std::min(c.left, run.begin);
    c.right = std::max(c.right, run.end - 1);
    c.bottom = std::max(c.bottom, run.y);  // runs come in raster order: top is the first run's
    c.first_block = std::min(c.first_block, static_cast<long long>(run.y / 2) * block_cols + run.begin / 2);
    int* label_row = labels_.ptr<int>(run.y);
    std::fill(label_row + run.begin, label_row + run.end, label);
  }
  for (std::size_t label = 1; label < components_.size(); ++label) {
    const long long block = components_[label].first_block;
    if (block < last_block) in_block_order = false;
    last_block = block;
  }
  // Found in pixel order; OpenCV numbers by block.
  if (!in_block_order) renumberInBlockOrder();
  return static_cast<int>(components_.size());
}

void ComponentLabeller::renumberInBlockOrder() {
  order_.resize(components_.size() - 1);
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i) + 1;
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    return components_[static_cast<std::size_t>(a)].first_block < components_[static_cast<std::size_t>(b)].first_block;
  });
  sorted_.assign(1, Component{});
  renumber_.assign(components_.size(), 0);
  for (std::size_t i = 0; i < order_.size(); ++i) {
    renumber_[static_cast<std::size_t>(order_[i])] = static_cast<int>(i) + 1;
    sorted_.push_back(components_[static_cast<std::size_t>(order_[i])]);
  }
  components_.swap(sorted_);
  for (int y = 0; y < labels_.rows; ++y) {
    int* label_row = labels_.ptr<int>(y);
    for (int x = 0; x < labels_.cols; ++x) label_row[x] = renumber_[static_cast<std::size_t>(label_row[x])];
  }
}

}  // namespace docksight::core
