docksight_add_plugin(docksight_solver_homing
  NAMESPACE docksight::plugins::homing
  METADATA metadata.json
  SOURCES homing_plugin.hpp homing_plugin.cpp)
