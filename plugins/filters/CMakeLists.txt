# One folder per filters plugin.
add_subdirectory(kalman)
