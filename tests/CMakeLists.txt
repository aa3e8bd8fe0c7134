# docksight_add_qtest(<name> SOURCES <src>... [LIBRARIES <lib>...] [LABELS <label>...]
#                     [ENVIRONMENT <VAR=value>...])
# One QtTest executable per tested class, registered with CTest.
function(docksight_add_qtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBRARIES;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE docksight::core Qt6::Test ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/fixtures)
  target_compile_definitions(${name} PRIVATE
    DOCKSIGHT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    DOCKSIGHT_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
    DOCKSIGHT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  docksight_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}"
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${ARG_ENVIRONMENT}")
endfunction()

# docksight_add_benchmark(<name> SOURCES <src>... [LIBRARIES <lib>...])
function(docksight_add_benchmark name)
  if(NOT DOCKSIGHT_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE docksight::core benchmark::benchmark ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE DOCKSIGHT_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/benchmarks")
  docksight_set_warnings(${name})
endfunction()

add_subdirectory(fixtures)
add_subdirectory(unit)
add_subdirectory(integration)
if(DOCKSIGHT_UI)
  add_subdirectory(gui)
endif()
add_subdirectory(benchmarks)
# The fuzz targets' seed corpora, replayed in every ordinary build (see tests/fuzz).
add_subdirectory(fuzz)
