# The "colour" LED identifier. The classifier and the identifier are a static library so that
# tests and benchmarks link it; the plugin module wraps it in its factory.
add_library(docksight_colour_identifier STATIC colour_classifier.cpp colour_identifier.cpp)
docksight_embed_metadata(docksight_colour_identifier METADATA metadata.json
  NAMESPACE docksight::plugins::colour)
target_include_directories(docksight_colour_identifier PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_colour_identifier PUBLIC docksight::core)
set_target_properties(docksight_colour_identifier PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_colour_identifier)

docksight_add_plugin(docksight_identifier_colour
  METADATA metadata.json
  SOURCES colour_plugin.hpp
  LIBRARIES docksight_colour_identifier)
