#pragma once
// The Qt plugin object: a factory of threshold detectors, one per camera.
#include "docksight/interfaces/plugin_factory.hpp"
#include "threshold_detector.hpp"

namespace docksight::plugins::threshold {

class ThresholdDetectorPlugin final : public core::DetectorFactoryOf<ThresholdDetector> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_LED_DETECTOR_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::LedDetectorFactory)
};

}  // namespace docksight::plugins::threshold
