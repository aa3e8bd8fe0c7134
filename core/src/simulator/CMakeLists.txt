# Sources of the simulator area, added to docksight_core.
target_sources(docksight_core PRIVATE
  background_clutter.cpp
  electron_image.cpp
  exposure_motion.cpp
  fixed_pattern.cpp
  image_effects.cpp
  led_emission.cpp
  manual_pilot.cpp
  occlusion.cpp
  other_sources.cpp
  psf_raster.cpp
  random.cpp
  scene_conditions.cpp
  scene_renderer.cpp
  exposure_schedule.cpp
  sensor_model.cpp
  simulation_run.cpp
  error_budget.cpp
  true_world.cpp
  water_model.cpp
  scenarios/barge_scenario.cpp
  scenarios/docking_scenario.cpp
  scenarios/scenario_defaults.cpp
  scenarios/scenario_factory.cpp
  scenarios/static_scenario.cpp
)
