# One program per parser. With DOCKSIGHT_FUZZ (clang) each is a libFuzzer program that
# tests/fuzz/run_fuzzers.sh runs for a bounded time; in the ordinary builds each is linked with
# replay_main.cpp and replays its seed corpus, corpus/<target>/, as a CTest test, so every
# input ever added there (seeds and the reproducers of defects found) is checked on every build.
set(DOCKSIGHT_FUZZ_TARGETS
  camera_json
  uuv_json
  configuration
  plugin_metadata
  frames_csv
  truth_csv
  results_csv
  frame_image
  pose_datagram)

foreach(target IN LISTS DOCKSIGHT_FUZZ_TARGETS)
  set(program fuzz_${target})
  if(DOCKSIGHT_FUZZ)
    add_executable(${program} fuzz_${target}.cpp)
    target_link_options(${program} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${program} fuzz_${target}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${target} COMMAND ${program} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT 120 LABELS "fuzz")
  endif()
  target_link_libraries(${program} PRIVATE docksight::core)
  target_compile_definitions(${program} PRIVATE DOCKSIGHT_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
  set_target_properties(${program} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
  docksight_set_warnings(${program})
endforeach()
