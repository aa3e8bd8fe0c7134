# Benchmarks of docking studies: a trial's throughput and the local runner's speed-up.
docksight_add_benchmark(bench_study SOURCES bench_study.cpp)
if(TARGET bench_study)
  target_compile_definitions(bench_study PRIVATE DOCKSIGHT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(bench_study docksight-cli docksight_detector_threshold docksight_detector_gradient
    docksight_identifier_geometry docksight_solver_watt_lsq docksight_source_simulator)
endif()
