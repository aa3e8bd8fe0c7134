// The `sequence` source plugin's factory.
#include "docksight/interfaces/plugin_factory.hpp"
#include "sequence_source.hpp"

namespace docksight::plugins::sequence {

class SequenceSourcePlugin final : public core::SourceFactoryOf<SequenceSource> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_FRAME_SOURCE_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::FrameSourceFactory)
};

}  // namespace docksight::plugins::sequence

#include "sequence_plugin.moc"
