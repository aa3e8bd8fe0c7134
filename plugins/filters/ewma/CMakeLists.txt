# The "ewma" pose filter, the baseline. A static library so that tests link it; the plugin
# module wraps it in its factory.
add_library(docksight_ewma_filter STATIC ewma_filter.cpp)
docksight_embed_metadata(docksight_ewma_filter METADATA metadata.json NAMESPACE docksight::plugins::ewma)
target_include_directories(docksight_ewma_filter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_ewma_filter PUBLIC docksight::core)
set_target_properties(docksight_ewma_filter PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_ewma_filter)

docksight_add_plugin(docksight_filter_ewma
  METADATA metadata.json
  SOURCES ewma_plugin.hpp
  LIBRARIES docksight_ewma_filter)
