#pragma once
// The Qt plugin object: a factory of Kalman pose filters, one per camera.
#include "docksight/interfaces/plugin_factory.hpp"
#include "kalman_filter.hpp"

namespace docksight::plugins::kalman {

class KalmanFilterPlugin final : public core::FilterFactoryOf<KalmanPoseFilter> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_POSE_FILTER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::PoseFilterFactory)
};

}  // namespace docksight::plugins::kalman
