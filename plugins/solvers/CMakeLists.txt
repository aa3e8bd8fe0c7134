# One folder per solver plugin.
add_subdirectory(watt-lsq)
add_subdirectory(opencv-pnp)
add_subdirectory(homing)
add_subdirectory(multi-camera)
