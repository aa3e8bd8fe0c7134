# docksight-cli: main.cpp and one file per subcommand; the work happens in core.
add_executable(docksight-cli
  cli/main.cpp
  cli/commands.hpp
  cli/pipeline_setup.cpp
  cli/pipeline_setup.hpp
  cli/command_plugins.cpp
  cli/command_simulate.cpp
  cli/controller_exposure.cpp
  cli/controller_exposure.hpp
  cli/simulate_image_effects.cpp
  cli/simulate_image_effects.hpp
  cli/simulate_checkerboard.cpp
  cli/simulate_checkerboard.hpp
  cli/process_rig.cpp
  cli/simulate_cover.cpp
  cli/simulate_rig.cpp
  cli/simulate_rig.hpp
  cli/command_calibrate_checkerboard.cpp
  cli/command_process.cpp
  cli/command_eval.cpp
  cli/command_record.cpp
  cli/command_compare.cpp
  cli/command_codes.cpp
  cli/command_listen.cpp
  cli/command_calibrate.cpp
  cli/calibration_report.cpp
  cli/calibration_report.hpp
  cli/output_paths.cpp
  cli/output_paths.hpp
  cli/command_study.cpp
  cli/study_options.cpp
  cli/study_options.hpp
  cli/study_progress.cpp
  cli/study_progress.hpp
  cli/study_local_runner.cpp
  cli/study_local_runner.hpp
  cli/study_slurm.cpp
  cli/study_slurm.hpp
  cli/study_slurm_script.cpp
  cli/study_slurm_script.hpp)
target_link_libraries(docksight-cli PRIVATE docksight::core)
target_compile_definitions(docksight-cli PRIVATE DOCKSIGHT_VERSION="${PROJECT_VERSION}")
docksight_set_warnings(docksight-cli)
install(TARGETS docksight-cli RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION share/docksight)

if(DOCKSIGHT_UI)
  add_subdirectory(console)
endif()
