docksight_add_plugin(docksight_source_sequence METADATA metadata.json
  NAMESPACE docksight::plugins::sequence
  SOURCES sequence_plugin.cpp sequence_source.cpp sequence_source.hpp)
