docksight_add_plugin(docksight_source_simulator METADATA metadata.json
  NAMESPACE docksight::plugins::simulator
  SOURCES simulator_plugin.cpp simulator_source.cpp simulator_source.hpp)
