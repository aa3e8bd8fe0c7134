#pragma once
// One image from a camera with the metadata needed to interpret it. Published once as
// FramePtr (shared, const); no stage writes into a published frame's pixels.
#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include "docksight/ground_truth.hpp"

namespace docksight::core {

struct Frame final {
  cv::Mat image;                 // CV_8UC1, CV_16UC1, CV_8UC3 or CV_16UC3 (BGR)
  std::uint64_t sequence = 0;    // frame number from the source, increasing
  std::int64_t timestamp_ns = 0; // frame time (exposure start), not the wall clock of arrival
  double exposure_us = 0.0;      // exposure the camera applied to this frame
  double gain_db = 0.0;          // gain the camera applied to this frame
  // False when the source cannot say what exposure and gain the frame was taken with (a video
  // file, a folder of images): exposure_us and gain_db then mean nothing and nothing may use them.
  bool exposure_known = true;
  std::string camera_id;
  int significant_bits = 8;      // 8, 10, 12 or 16: full scale is 2^bits - 1
  std::shared_ptr<const GroundTruth> truth;  // only when the source knows it

  double fullScale() const { return static_cast<double>((1u << significant_bits) - 1u); }
  double timestamp_s() const { return static_cast<double>(timestamp_ns) * 1e-9; }
};

using FramePtr = std::shared_ptr<const Frame>;

// Empty when the frame can be processed, otherwise why not (empty, unsupported type, ...).
std::string frameProblem(const Frame& frame);

}  // namespace docksight::core
