# One folder per source plugin.
add_subdirectory(simulator)
add_subdirectory(sequence)
if(DOCKSIGHT_PLUGIN_ARAVIS)
  add_subdirectory(aravis)
endif()
add_subdirectory(video)
