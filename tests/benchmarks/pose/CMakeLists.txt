# Benchmarks of the pose area.
docksight_add_benchmark(bench_solvers SOURCES bench_solvers.cpp LIBRARIES opencv_calib3d)
if(TARGET bench_solvers)
  add_dependencies(bench_solvers docksight_solver_watt_lsq)  # the full solve runs the plugin
endif()
docksight_add_benchmark(bench_identification SOURCES bench_identification.cpp LIBRARIES docksight_geometry_identifier)
docksight_add_benchmark(bench_multi_camera SOURCES bench_multi_camera.cpp)
docksight_add_benchmark(bench_flash_identification SOURCES bench_flash_identification.cpp
  LIBRARIES docksight_flashing_identifier)
