# The "udp" pose output. A static library so that tests and benchmarks link it; the plugin
# module wraps it in its factory.
add_library(docksight_udp_output STATIC udp_output.cpp)
docksight_embed_metadata(docksight_udp_output METADATA metadata.json NAMESPACE docksight::plugins::udp)
target_include_directories(docksight_udp_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_udp_output PUBLIC docksight::core)
set_target_properties(docksight_udp_output PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_udp_output)

docksight_add_plugin(docksight_output_udp
  METADATA metadata.json
  SOURCES udp_plugin.hpp
  LIBRARIES docksight_udp_output)
