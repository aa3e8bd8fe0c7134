#pragma once
// Decoded images (any of OpenCV's 8/16-bit, 1-4 channel layouts) to the frame types the
// pipeline processes: CV_8UC1, CV_16UC1 or CV_8UC3 (BGR).
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "docksight/camera_model.hpp"
#include "docksight/status.hpp"

namespace docksight::plugins::video {

// The `pixel_format` parameter's choices.
enum class PixelChoice { Keep, Mono, Mono8, Bgr8 };

std::optional<PixelChoice> pixelChoiceFromString(const std::string& text);

// The frame image for `decoded`, or why it cannot become one (the caller names the file).
core::Result<cv::Mat> toFrameImage(const cv::Mat& decoded, PixelChoice choice);

// "64x48 mono8", for messages; the type in OpenCV's words when it is not a frame type.
std::string describeImage(const cv::Mat& image);

// The camera model's name for a frame image's type (frame images only).
core::PixelFormat pixelFormatOf(const cv::Mat& frame_image);

}  // namespace docksight::plugins::video
