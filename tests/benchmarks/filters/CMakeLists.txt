# Benchmarks of the pose filters.
docksight_add_benchmark(bench_kalman SOURCES bench_kalman.cpp LIBRARIES docksight_kalman_filter)
