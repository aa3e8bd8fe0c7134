# The "threshold" LED detector. The algorithm is a static library so that tests link it; the
# plugin module wraps it in its factory.
add_library(docksight_threshold_detector STATIC threshold_detector.cpp)
docksight_embed_metadata(docksight_threshold_detector METADATA metadata.json
  NAMESPACE docksight::plugins::threshold)
target_include_directories(docksight_threshold_detector PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_threshold_detector PUBLIC docksight::core)
set_target_properties(docksight_threshold_detector PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_threshold_detector)

docksight_add_plugin(docksight_detector_threshold
  METADATA metadata.json
  SOURCES threshold_plugin.hpp
  LIBRARIES docksight_threshold_detector)
