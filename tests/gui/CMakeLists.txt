# The console's tests. Panel tests run on QT_QPA_PLATFORM=offscreen; the OpenGL tests (the 3-D
# view, the screenshot) need a display and run through run_with_display.sh, which starts a
# virtual X server (xvfb-run) when DISPLAY is unset.
foreach(test frame_image ignore_mask log_scale video_view tracker_panel exposure_panel parameter_panel
        health_bar pose_plot_panel console_options main_window manual_docking_panel event_log alarm_conditions
        configuration_menu window_persistence operator_cues)
  docksight_add_qtest(tst_${test} SOURCES tst_${test}.cpp LIBRARIES docksight::ui LABELS gui)
endforeach()
add_dependencies(tst_main_window docksight_detector_threshold docksight_detector_gradient)
# A manual run flies the real simulator through the console's default pipeline.
add_dependencies(tst_manual_docking_panel docksight_source_simulator docksight_detector_threshold
  docksight_detector_gradient docksight_solver_watt_lsq)
# A live session of the console's default pipeline (the simulator) saves and loads configurations.
add_dependencies(tst_configuration_menu docksight_source_simulator docksight_detector_threshold
                 docksight_detector_gradient docksight_identifier_geometry docksight_solver_watt_lsq)
add_dependencies(tst_window_persistence docksight_source_simulator docksight_detector_threshold
                 docksight_detector_gradient)
add_dependencies(tst_operator_cues docksight_detector_threshold docksight_detector_gradient)
# Plugins > Identifier swaps the identifier of a running simulator session.
docksight_add_qtest(tst_identifier_swap SOURCES tst_identifier_swap.cpp LIBRARIES docksight::ui LABELS gui)
add_dependencies(tst_identifier_swap docksight_source_simulator docksight_detector_threshold
  docksight_detector_gradient docksight_identifier_geometry docksight_identifier_flashing docksight_solver_watt_lsq)
# The parameter panel builds an editor for a parameter the fixture plugin declares only in its metadata.
target_compile_definitions(tst_parameter_panel PRIVATE DOCKSIGHT_FIXTURE_PLUGIN_DIR="${DOCKSIGHT_FIXTURE_PLUGIN_DIR}")
add_dependencies(tst_parameter_panel docksight_fixture_plugins)
# Recording a simulator run and replaying it through the console.
docksight_add_qtest(tst_recording_replay SOURCES tst_recording_replay.cpp LIBRARIES docksight::ui LABELS gui TIMEOUT 600)
add_dependencies(tst_recording_replay docksight_source_simulator docksight_source_sequence docksight_detector_threshold
  docksight_detector_gradient docksight_identifier_geometry docksight_solver_watt_lsq)
# A manual docking run recorded and replayed; the recorder's overflow as an operator cue.
docksight_add_qtest(tst_manual_run_recording SOURCES tst_manual_run_recording.cpp LIBRARIES docksight::ui LABELS gui
  TIMEOUT 600)
add_dependencies(tst_manual_run_recording docksight_source_simulator docksight_source_sequence
  docksight_detector_threshold docksight_detector_gradient docksight_identifier_geometry docksight_solver_watt_lsq)
# Which source takes --input or --scenario is read from the source plugins.
add_dependencies(tst_console_options docksight_source_simulator docksight_source_sequence)

# docksight_add_gl_test(<name> SOURCES <src>... [DEPENDS <target>...])
function(docksight_add_gl_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE docksight::ui Qt6::Test)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/fixtures)
  target_compile_definitions(${name} PRIVATE
    DOCKSIGHT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    DOCKSIGHT_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
    DOCKSIGHT_BINARY_DIR="${CMAKE_BINARY_DIR}"
    DOCKSIGHT_CONSOLE_EXECUTABLE="$<TARGET_FILE:docksight>")
  set_target_properties(${name} PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  docksight_set_warnings(${name})
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:${name}>)
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS "gui;gl" ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endfunction()

docksight_add_gl_test(tst_scene_view SOURCES tst_scene_view.cpp)
docksight_add_gl_test(tst_console_screenshot SOURCES tst_console_screenshot.cpp
  DEPENDS docksight docksight_source_simulator docksight_detector_threshold docksight_detector_gradient
          docksight_solver_watt_lsq)

# In the sanitizer build: these tests load the system's OpenGL driver (Mesa), which is unloaded
# at exit with allocations LeakSanitizer reports from an unknown module and cannot attribute or
# suppress by name. Leak checking is off for them alone; ASan's memory errors and UBSan still
# apply, and every other test keeps leak checking.
if(DOCKSIGHT_SANITIZE)
  foreach(test tst_main_window tst_manual_docking_panel tst_recording_replay tst_manual_run_recording tst_configuration_menu tst_window_persistence tst_operator_cues
               tst_identifier_swap
               tst_scene_view tst_console_screenshot)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:detect_odr_violation=0")
  endforeach()
endif()
