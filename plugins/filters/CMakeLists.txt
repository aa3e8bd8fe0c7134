# One folder per filters plugin.
add_subdirectory(kalman)
add_subdirectory(ewma)
