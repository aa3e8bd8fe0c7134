add_subdirectory(simulator)
add_subdirectory(detection)
add_subdirectory(pose)
add_subdirectory(filters)
