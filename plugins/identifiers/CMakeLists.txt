# One folder per identifier plugin.
add_subdirectory(geometry)
add_subdirectory(flashing)
add_subdirectory(colour)
add_subdirectory(ground-truth)
