# Benchmarks of the pose area.
docksight_add_benchmark(bench_solvers SOURCES bench_solvers.cpp LIBRARIES opencv_calib3d)
docksight_add_benchmark(bench_identification SOURCES bench_identification.cpp)
