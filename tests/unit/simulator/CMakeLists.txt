# Unit tests of the simulator area.
add_library(docksight_simulator_test_support STATIC rendered_measures.cpp rendered_measures.hpp)
target_link_libraries(docksight_simulator_test_support PUBLIC docksight::core)
docksight_set_warnings(docksight_simulator_test_support)

docksight_add_qtest(tst_scene_renderer SOURCES tst_scene_renderer.cpp simulator_test_support.hpp)
docksight_add_qtest(tst_image_effects SOURCES tst_image_effects.cpp simulator_test_support.hpp
  LIBRARIES docksight_simulator_test_support)
docksight_add_qtest(tst_scenario SOURCES tst_scenario.cpp)
docksight_add_qtest(tst_manual_pilot SOURCES tst_manual_pilot.cpp)
docksight_add_qtest(tst_simulator_calibration SOURCES tst_simulator_calibration.cpp simulator_test_support.hpp
  LIBRARIES docksight_simulator_test_support)
docksight_add_qtest(tst_simulation_run SOURCES tst_simulation_run.cpp simulator_test_support.hpp)
if(TARGET docksight_source_simulator)
  docksight_add_qtest(tst_simulator_source SOURCES tst_simulator_source.cpp LIBRARIES docksight_simulator_test_support)
  add_dependencies(tst_simulator_source docksight_source_simulator)
endif()
docksight_add_qtest(tst_simulated_exposure SOURCES tst_simulated_exposure.cpp simulator_test_support.hpp)
docksight_add_qtest(tst_error_budget SOURCES tst_error_budget.cpp)
docksight_add_qtest(tst_true_world SOURCES tst_true_world.cpp simulator_test_support.hpp)
# The checkerboard scenario (renderer, poses, run) for the in-water calibration.
docksight_add_qtest(tst_checkerboard_renderer SOURCES tst_checkerboard_renderer.cpp simulator_test_support.hpp
  LIBRARIES opencv_imgproc)
# The pool scenario: colour camera, halos, the lit dock and pool, bgr16.
docksight_add_qtest(tst_pool_scenario SOURCES tst_pool_scenario.cpp LIBRARIES opencv_imgproc)
