docksight_add_plugin(docksight_solver_multi_camera
  METADATA metadata.json
  NAMESPACE docksight::plugins::multi_camera
  SOURCES multi_camera_plugin.hpp multi_camera_plugin.cpp)
