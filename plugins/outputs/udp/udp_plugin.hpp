#pragma once
// The Qt plugin object: a factory of UDP pose outputs.
#include "docksight/interfaces/plugin_factory.hpp"
#include "udp_output.hpp"

namespace docksight::plugins::udp {

class UdpOutputPlugin final : public core::OutputFactoryOf<UdpPoseOutput> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_POSE_OUTPUT_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::PoseOutputFactory)
};

}  // namespace docksight::plugins::udp
