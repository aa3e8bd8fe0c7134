# Sources of the pose area, added to docksight_core.
target_sources(docksight_core PRIVATE
  euler_derivatives.cpp
  pose_observations.cpp
  euler_least_squares.cpp
  watt_lsq_solver.cpp
  multi_camera_lsq.cpp
  p3p.cpp
  reprojection.cpp
  rig_view.cpp
  pose_refinement.cpp
  cramer_rao.cpp
  homing.cpp
  camera_rig.cpp
  solution_checks.cpp
  watt_lsq_pose.cpp
  multi_camera_pose.cpp
  led_visibility.cpp
  pose_error_statistics.cpp
  pose_consistency.cpp
  model_uncertainty.cpp
)
