# Sources of the detection area, added to docksight_core.
target_sources(docksight_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/blob_colour.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bloom_fragments.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/blob_finder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/certainty.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/colour_contrast.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/component_labeller.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contrast_rows.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/detections_csv.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fusion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/led_shape.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mono_image.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/percentile.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pixel_runs.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_scale.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/search_windows.cpp
)
# The contrast row kernel is a plain loop written for the vectoriser, which needs -O3 to take
# it. Source properties belong to the directory that creates docksight_core.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/contrast_rows.cpp TARGET_DIRECTORY docksight_core
  PROPERTIES COMPILE_OPTIONS -O3)
if(DOCKSIGHT_CPU_DISPATCH)
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/contrast_rows.cpp TARGET_DIRECTORY docksight_core APPEND
    PROPERTY COMPILE_DEFINITIONS DOCKSIGHT_CPU_DISPATCH=1)
endif()
