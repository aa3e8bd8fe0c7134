# Benchmarks of the checkerboard calibration and its scenario.
docksight_add_benchmark(bench_checkerboard SOURCES bench_checkerboard.cpp)
