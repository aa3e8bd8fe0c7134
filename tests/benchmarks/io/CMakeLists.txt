# Benchmarks of recording.
docksight_add_benchmark(bench_recording SOURCES bench_recording.cpp)
