// The `aravis` source plugin's factory.
#include "docksight/interfaces/plugin_factory.hpp"
#include "aravis_source.hpp"

namespace docksight::plugins::aravis {

class AravisSourcePlugin final : public core::SourceFactoryOf<AravisSource> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_FRAME_SOURCE_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::FrameSourceFactory)
};

}  // namespace docksight::plugins::aravis

#include "aravis_plugin.moc"
