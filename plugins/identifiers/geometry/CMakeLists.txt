# The "geometry" LED identifier. The rule is a static library so that tests and benchmarks
# link it; the plugin module wraps it in its factory.
add_library(docksight_geometry_identifier STATIC geometry_identifier.cpp layout_analysis.cpp layout_assignment.cpp)
docksight_embed_metadata(docksight_geometry_identifier METADATA metadata.json
  NAMESPACE docksight::plugins::geometry)
target_include_directories(docksight_geometry_identifier PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_geometry_identifier PUBLIC docksight::core)
set_target_properties(docksight_geometry_identifier PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_geometry_identifier)

docksight_add_plugin(docksight_identifier_geometry
  METADATA metadata.json
  SOURCES geometry_plugin.hpp
  LIBRARIES docksight_geometry_identifier)
