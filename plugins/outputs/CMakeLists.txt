# One folder per output plugin.
add_subdirectory(udp)
