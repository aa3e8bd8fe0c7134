docksight_add_plugin(docksight_solver_opencv_pnp
  NAMESPACE docksight::plugins::opencv_pnp
  METADATA metadata.json
  SOURCES opencv_pnp_plugin.hpp opencv_pnp_plugin.cpp
  LIBRARIES opencv_calib3d)
