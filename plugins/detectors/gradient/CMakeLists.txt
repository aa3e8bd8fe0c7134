# The "gradient" LED detector. The algorithm is a static library so that tests link it; the
# plugin module wraps it in its factory.
add_library(docksight_gradient_detector STATIC gradient_detector.cpp gradient_image.cpp gradient_rows.cpp)
# The row kernels are plain loops written for the vectoriser, which needs -O3 to take them all.
set_source_files_properties(gradient_rows.cpp PROPERTIES COMPILE_OPTIONS -O3)
if(DOCKSIGHT_CPU_DISPATCH)
  set_property(SOURCE gradient_rows.cpp APPEND PROPERTY COMPILE_DEFINITIONS DOCKSIGHT_CPU_DISPATCH=1)
endif()
docksight_embed_metadata(docksight_gradient_detector METADATA metadata.json
  NAMESPACE docksight::plugins::gradient)
target_include_directories(docksight_gradient_detector PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_gradient_detector PUBLIC docksight::core)
set_target_properties(docksight_gradient_detector PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_gradient_detector)

docksight_add_plugin(docksight_detector_gradient
  METADATA metadata.json
  SOURCES gradient_plugin.hpp
  LIBRARIES docksight_gradient_detector)
