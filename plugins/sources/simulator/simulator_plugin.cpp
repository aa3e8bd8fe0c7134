// The `simulator` source plugin's factory.
#include "docksight/interfaces/plugin_factory.hpp"
#include "simulator_source.hpp"

namespace docksight::plugins::simulator {

class SimulatorSourcePlugin final : public core::SourceFactoryOf<SimulatorSource> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_FRAME_SOURCE_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::FrameSourceFactory)
};

}  // namespace docksight::plugins::simulator

#include "simulator_plugin.moc"
