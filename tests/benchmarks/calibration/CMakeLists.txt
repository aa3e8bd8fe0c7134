# Benchmarks of the calibration area: the checkerboard calibration and its scenario, the fit to sequences.
docksight_add_benchmark(bench_checkerboard SOURCES bench_checkerboard.cpp)
docksight_add_benchmark(bench_calibration_fit SOURCES bench_calibration_fit.cpp)
