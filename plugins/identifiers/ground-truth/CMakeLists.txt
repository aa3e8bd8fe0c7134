# The "ground-truth" LED identifier (evaluation only). A static library so that tests link it; the
# plugin module wraps it in its factory.
add_library(docksight_truth_identifier STATIC truth_identifier.cpp)
docksight_embed_metadata(docksight_truth_identifier METADATA metadata.json
  NAMESPACE docksight::plugins::truth)
target_include_directories(docksight_truth_identifier PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_truth_identifier PUBLIC docksight::core)
set_target_properties(docksight_truth_identifier PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_truth_identifier)

docksight_add_plugin(docksight_identifier_ground_truth
  METADATA metadata.json
  SOURCES truth_plugin.hpp
  LIBRARIES docksight_truth_identifier)
