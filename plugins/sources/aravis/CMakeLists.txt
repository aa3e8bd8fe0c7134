find_package(PkgConfig REQUIRED)
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)
docksight_add_plugin(docksight_source_aravis METADATA metadata.json
  NAMESPACE docksight::plugins::aravis
  SOURCES aravis_plugin.cpp aravis_source.cpp aravis_source.hpp
  LIBRARIES PkgConfig::ARAVIS)
