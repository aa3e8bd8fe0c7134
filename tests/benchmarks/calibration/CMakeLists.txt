# Benchmarks of the calibration area.
docksight_add_benchmark(bench_calibration_fit SOURCES bench_calibration_fit.cpp)
