#pragma once
// The Qt plugin object: a factory of EWMA pose filters, one per camera.
#include "docksight/interfaces/plugin_factory.hpp"
#include "ewma_filter.hpp"

namespace docksight::plugins::ewma {

class EwmaFilterPlugin final : public core::FilterFactoryOf<EwmaPoseFilter> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_POSE_FILTER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::PoseFilterFactory)
};

}  // namespace docksight::plugins::ewma
