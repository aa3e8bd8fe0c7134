# One folder per identifier plugin.
add_subdirectory(geometry)
