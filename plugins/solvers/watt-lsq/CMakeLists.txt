docksight_add_plugin(docksight_solver_watt_lsq
  METADATA metadata.json
  NAMESPACE docksight::plugins::watt_lsq
  SOURCES watt_lsq_plugin.hpp watt_lsq_plugin.cpp)
