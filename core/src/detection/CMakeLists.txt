# Sources of the detection area, added to docksight_core.
target_sources(docksight_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/blob_finder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/certainty.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/colour_contrast.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/component_labeller.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/detections_csv.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fusion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/led_shape.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mono_image.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/percentile.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_scale.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/search_windows.cpp
)
