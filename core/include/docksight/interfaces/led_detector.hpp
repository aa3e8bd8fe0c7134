#pragma once
// Finds LED candidates in one frame.
#include <memory>
#include <vector>

#include <QtPlugin>
#include <opencv2/core/mat.hpp>

#include "docksight/camera_model.hpp"
#include "docksight/detection.hpp"
#include "docksight/frame.hpp"
#include "docksight/interfaces/plugin_context.hpp"
#include "docksight/parameters.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct DetectorInput final {
  const Frame* frame = nullptr;
  // Operator mask, CV_8UC1 of the frame's size: non-zero pixels are ignored. Empty: none.
  cv::Mat ignore_mask;
  // Windows to search (predicted LED positions). Empty: the whole frame.
  std::vector<cv::Rect> regions_of_interest;
  // The models the pipeline believes (may be null: a detector then works as for the default
  // camera and white LEDs). The camera scales pixel sizes and undistorts blob shapes; the UUV
  // model's LED colours choose the `auto` channel. Appended last so that the leading members
  // keep their layout.
  const CameraModel* camera = nullptr;
  const UuvModel* uuv = nullptr;
};

class LedDetector {
 public:
  virtual ~LedDetector() = default;
  // Validated values by name; takes effect from the next detect() call.
  virtual Status setParameters(const ParameterSet& parameters) = 0;
  // Candidates with certainty, unsorted. A frame the detector cannot read gives an error
  // status, never a crash.
  virtual Result<std::vector<Detection>> detect(const DetectorInput& input) = 0;
};

class LedDetectorFactory {
 public:
  virtual ~LedDetectorFactory() = default;
  virtual std::unique_ptr<LedDetector> createDetector(const PluginContext& context) = 0;
};

}  // namespace docksight::core

#define DOCKSIGHT_LED_DETECTOR_IID "org.docksight.LedDetector/1"
Q_DECLARE_INTERFACE(docksight::core::LedDetectorFactory, DOCKSIGHT_LED_DETECTOR_IID)
