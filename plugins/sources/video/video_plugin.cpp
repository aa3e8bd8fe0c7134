// The `video` source plugin's factory.
#include "docksight/interfaces/plugin_factory.hpp"
#include "video_source.hpp"

namespace docksight::plugins::video {

class VideoSourcePlugin final : public core::SourceFactoryOf<VideoSource> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_FRAME_SOURCE_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::FrameSourceFactory)
};

}  // namespace docksight::plugins::video

#include "video_plugin.moc"
