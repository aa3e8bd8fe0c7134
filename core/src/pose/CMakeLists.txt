# Sources of the pose area, added to docksight_core.
target_sources(docksight_core PRIVATE
  euler_derivatives.cpp
  pose_observations.cpp
  watt_lsq_solver.cpp
  p3p.cpp
  reprojection.cpp
  pose_refinement.cpp
  cramer_rao.cpp
  homing.cpp
  solution_checks.cpp
  watt_lsq_pose.cpp
  led_visibility.cpp
  pose_error_statistics.cpp
  pose_consistency.cpp
  model_uncertainty.cpp
)
