# One folder per detector plugin.
add_subdirectory(threshold)
add_subdirectory(gradient)
