# Benchmarks of the pose outputs.
docksight_add_benchmark(bench_pose_output SOURCES bench_pose_output.cpp LIBRARIES docksight_udp_output)
