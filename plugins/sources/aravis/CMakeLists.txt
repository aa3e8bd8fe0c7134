find_package(PkgConfig REQUIRED)
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)

# Pixel formats and their conversion: a static library so that tests link it.
add_library(docksight_aravis_image STATIC aravis_image.cpp aravis_image.hpp)
target_include_directories(docksight_aravis_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_aravis_image PUBLIC docksight::core PkgConfig::ARAVIS)
set_target_properties(docksight_aravis_image PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_aravis_image)

# Which exposure each frame was taken at: a static library so that tests link it.
add_library(docksight_aravis_exposure STATIC exposure_timeline.cpp exposure_timeline.hpp)
target_include_directories(docksight_aravis_exposure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(docksight_aravis_exposure PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_aravis_exposure)

docksight_add_plugin(docksight_source_aravis METADATA metadata.json
  NAMESPACE docksight::plugins::aravis
  SOURCES aravis_plugin.cpp aravis_source.cpp aravis_source.hpp
  LIBRARIES docksight_aravis_image docksight_aravis_exposure PkgConfig::ARAVIS)
