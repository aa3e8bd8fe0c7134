# Sources of the simulator area, added to docksight_core.
target_sources(docksight_core PRIVATE
  background_clutter.cpp
  checkerboard_poses.cpp
  checkerboard_renderer.cpp
  checkerboard_run.cpp
  electron_image.cpp
  led_emission.cpp
  manual_pilot.cpp
  occlusion.cpp
  other_sources.cpp
  psf_raster.cpp
  random.cpp
  scene_conditions.cpp
  scene_renderer.cpp
  sensor_model.cpp
  simulation_run.cpp
  water_model.cpp
  scenarios/barge_scenario.cpp
  scenarios/docking_scenario.cpp
  scenarios/scenario_defaults.cpp
  scenarios/scenario_factory.cpp
  scenarios/static_scenario.cpp
)
