#pragma once
// The Qt plugin object: a factory of gradient detectors, one per camera.
#include "docksight/interfaces/plugin_factory.hpp"
#include "gradient_detector.hpp"

namespace docksight::plugins::gradient {

class GradientDetectorPlugin final : public core::DetectorFactoryOf<GradientDetector> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_LED_DETECTOR_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::LedDetectorFactory)
};

}  // namespace docksight::plugins::gradient
