# docksight_embed_metadata(<target> METADATA <json> NAMESPACE <c++ namespace>)
# Makes a plugin's metadata.json, the file Qt embeds, readable from its C++ too:
# <target>'s sources include "plugin_metadata.hpp", which defines kPluginId and kMetadataJson
# (the whole document, for the parameter schema) in the namespace given. The id and the
# schema are written once, in the JSON.
function(docksight_embed_metadata target)
  cmake_parse_arguments(ARG "" "METADATA;NAMESPACE" "" ${ARGN})
  set(json_path "${CMAKE_CURRENT_SOURCE_DIR}/${ARG_METADATA}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${json_path}")
  file(READ "${json_path}" DOCKSIGHT_METADATA_JSON)
  string(JSON DOCKSIGHT_PLUGIN_ID ERROR_VARIABLE json_error GET "${DOCKSIGHT_METADATA_JSON}" id)
  if(json_error)
    message(FATAL_ERROR "${json_path}: no plugin id: ${json_error}")
  endif()
  set(DOCKSIGHT_PLUGIN_NAMESPACE "${ARG_NAMESPACE}")
  set(generated "${CMAKE_CURRENT_BINARY_DIR}/generated/${target}")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/plugin_metadata.hpp.in" "${generated}/plugin_metadata.hpp" @ONLY)
  target_include_directories(${target} PRIVATE "${generated}")
endfunction()

# docksight_add_plugin(<target> METADATA <json> SOURCES <src>... [LIBRARIES <lib>...]
#                      [NAMESPACE <c++ namespace>])
# Builds a Qt plugin (MODULE) into the plugin directory the registry searches. With NAMESPACE,
# the plugin's sources see its metadata as docksight_embed_metadata describes.
function(docksight_add_plugin target)
  cmake_parse_arguments(ARG "" "METADATA;NAMESPACE" "SOURCES;LIBRARIES" ${ARGN})
  qt_add_plugin(${target} SHARED CLASS_NAME ${target})
  target_sources(${target} PRIVATE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE docksight::core ${ARG_LIBRARIES})
  if(ARG_NAMESPACE)
    docksight_embed_metadata(${target} METADATA ${ARG_METADATA} NAMESPACE ${ARG_NAMESPACE})
  endif()
  docksight_set_warnings(${target})
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${DOCKSIGHT_PLUGIN_OUTPUT_DIR}"
    AUTOMOC ON
    PREFIX "lib")
  # moc must see the metadata file change to re-embed it.
  set_property(TARGET ${target} APPEND PROPERTY AUTOMOC_DEPEND_FILTERS "Q_PLUGIN_METADATA" "[\"']([^\"']+\\.json)[\"']")
  install(TARGETS ${target} LIBRARY DESTINATION ${DOCKSIGHT_PLUGIN_SUBDIR})
endfunction()
