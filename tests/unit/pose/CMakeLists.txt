# Unit tests of the pose area.
docksight_add_qtest(tst_watt_lsq_solver SOURCES tst_watt_lsq_solver.cpp pose_test_support.hpp LABELS pose)
docksight_add_qtest(tst_pose_refinement SOURCES tst_pose_refinement.cpp pose_test_support.hpp LABELS pose)
docksight_add_qtest(tst_pose_solvers SOURCES tst_pose_solvers.cpp pose_test_support.hpp LABELS pose)
# The solver test loads the plugins from the build tree.
add_dependencies(tst_pose_solvers docksight_solver_watt_lsq docksight_solver_opencv_pnp docksight_solver_homing
  docksight_solver_multi_camera)
docksight_add_qtest(tst_p3p SOURCES tst_p3p.cpp pose_test_support.hpp LIBRARIES opencv_calib3d LABELS pose)
docksight_add_qtest(tst_led_assignment SOURCES tst_led_assignment.cpp pose_test_support.hpp
  LIBRARIES docksight_geometry_identifier LABELS pose)
docksight_add_qtest(tst_layout_symmetry SOURCES tst_layout_symmetry.cpp pose_test_support.hpp
  LIBRARIES docksight_geometry_identifier LABELS pose)
docksight_add_qtest(tst_pose_error_statistics SOURCES tst_pose_error_statistics.cpp pose_test_support.hpp LABELS pose)
docksight_add_qtest(tst_pose_consistency SOURCES tst_pose_consistency.cpp pose_test_support.hpp LABELS pose)
docksight_add_qtest(tst_model_uncertainty SOURCES tst_model_uncertainty.cpp pose_test_support.hpp LABELS pose)
docksight_add_qtest(tst_multi_camera_solver SOURCES tst_multi_camera_solver.cpp pose_test_support.hpp LABELS pose)
# The rig fusion test solves with the multi-camera plugin and filters with kalman, from the build tree.
docksight_add_qtest(tst_rig_fusion SOURCES tst_rig_fusion.cpp pose_test_support.hpp LABELS pose)
add_dependencies(tst_rig_fusion docksight_solver_multi_camera docksight_solver_watt_lsq docksight_filter_kalman)
