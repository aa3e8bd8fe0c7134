# The "flashing" LED identifier. The decoder and the identifier are a static library so that
# tests and benchmarks link it; the plugin module wraps it in its factory.
add_library(docksight_flashing_identifier STATIC flash_decoder.cpp flashing_identifier.cpp)
docksight_embed_metadata(docksight_flashing_identifier METADATA metadata.json
  NAMESPACE docksight::plugins::flashing)
target_include_directories(docksight_flashing_identifier PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_flashing_identifier PUBLIC docksight::core)
set_target_properties(docksight_flashing_identifier PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_flashing_identifier)

docksight_add_plugin(docksight_identifier_flashing
  METADATA metadata.json
  SOURCES flashing_plugin.hpp
  LIBRARIES docksight_flashing_identifier)
