# Integration tests: the CLI and whole pipelines, run as a user runs them.
find_package(OpenCV 4.6 REQUIRED COMPONENTS videoio)
docksight_add_qtest(tst_cli SOURCES tst_cli.cpp LIBRARIES opencv_videoio)
add_dependencies(tst_cli docksight-cli docksight_fixture_plugins docksight_detector_threshold
  docksight_detector_gradient docksight_identifier_geometry docksight_identifier_flashing docksight_solver_watt_lsq docksight_source_simulator
  docksight_source_sequence docksight_source_video)

# docksight-cli calibrate on a simulated world whose truth differs from the believed models.
docksight_add_qtest(tst_calibrate SOURCES tst_calibrate.cpp LABELS calibration)
add_dependencies(tst_calibrate docksight-cli docksight_detector_threshold docksight_detector_gradient
  docksight_identifier_geometry docksight_solver_watt_lsq docksight_source_sequence)

# The pool scene's detection goal (issue 16), 8- and 16-bit colour, through simulate and eval.
docksight_add_qtest(tst_pool_detection SOURCES tst_pool_detection.cpp LABELS detection)
add_dependencies(tst_pool_detection docksight-cli docksight_detector_threshold docksight_detector_gradient
  docksight_identifier_geometry docksight_solver_watt_lsq docksight_source_sequence)

# Damaged inputs, outputs that are inputs, a full disk, signals: clear errors, no data lost.
docksight_add_qtest(tst_bad_input SOURCES tst_bad_input.cpp)
add_dependencies(tst_bad_input docksight-cli docksight_detector_threshold docksight_detector_gradient
  docksight_identifier_geometry docksight_solver_watt_lsq docksight_source_simulator docksight_source_sequence)

# docksight-cli study on a tiny plan: list, shards, determinism, resume, merge (README "Docking studies").
docksight_add_qtest(tst_study SOURCES tst_study.cpp LABELS study TIMEOUT 900)
add_dependencies(tst_study docksight-cli docksight_detector_threshold docksight_detector_gradient
  docksight_identifier_geometry docksight_solver_watt_lsq docksight_source_simulator)

# The sequence source plugin's pacing.
docksight_add_qtest(tst_sequence_source SOURCES tst_sequence_source.cpp)
add_dependencies(tst_sequence_source docksight_source_sequence)

# The video source plugin: video files and image folders (the test writes its videos with
# OpenCV's videoio, never highgui).
docksight_add_qtest(tst_video_source SOURCES tst_video_source.cpp LIBRARIES opencv_videoio)
add_dependencies(tst_video_source docksight_source_video)

# No Qt 5 library and no OpenCV highgui in any binary or plugin we build.
add_test(NAME check_no_qt5 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt5.sh ${CMAKE_BINARY_DIR})

# The aravis source against Aravis's fake GigE Vision camera on 127.0.0.1 (in process).
if(DOCKSIGHT_PLUGIN_ARAVIS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ARAVIS_TEST REQUIRED IMPORTED_TARGET aravis-0.8)
  docksight_add_qtest(tst_aravis_source SOURCES tst_aravis_source.cpp LIBRARIES PkgConfig::ARAVIS_TEST TIMEOUT 120)
  add_dependencies(tst_aravis_source docksight_source_aravis)
  # `record --source aravis` against the fake camera run as a process (started and stopped by the test).
  docksight_add_qtest(tst_record_aravis SOURCES tst_record_aravis.cpp TIMEOUT 300)
  add_dependencies(tst_record_aravis docksight-cli docksight_source_aravis docksight_detector_threshold
    docksight_detector_gradient docksight_identifier_geometry docksight_solver_watt_lsq)
  # The exposure each frame is labelled with, around exposure changes.
  docksight_add_qtest(tst_exposure_timeline SOURCES tst_exposure_timeline.cpp LIBRARIES docksight_aravis_exposure)
  # The source's pixel conversion on synthetic Bayer mosaics.
  docksight_add_qtest(tst_aravis_image SOURCES tst_aravis_image.cpp LIBRARIES docksight_aravis_image)
  # Camera loss: arv-fake-gv-camera-0.8 started, killed by its PID and restarted by the test.
  docksight_add_qtest(tst_aravis_camera_loss SOURCES tst_aravis_camera_loss.cpp LIBRARIES PkgConfig::ARAVIS_TEST
    TIMEOUT 240)
  add_dependencies(tst_aravis_camera_loss docksight_source_aravis docksight_detector_threshold)
  # Both fake cameras answer on 127.0.0.1's GigE Vision port: never at the same time.
  # The default pipeline tracking the simulator's UUV through the fake camera, which then disappears
  # and comes back.
  docksight_add_qtest(tst_aravis_tracking SOURCES tst_aravis_tracking.cpp LIBRARIES PkgConfig::ARAVIS_TEST TIMEOUT 400)
  add_dependencies(tst_aravis_tracking docksight_source_aravis docksight_detector_threshold docksight_detector_gradient
    docksight_identifier_geometry docksight_solver_watt_lsq)
  set_tests_properties(tst_aravis_source tst_aravis_camera_loss tst_record_aravis tst_aravis_tracking
    PROPERTIES RESOURCE_LOCK aravis_fake_camera_127_0_0_1)
endif()

# The pipeline in closed loop with the simulator (tracker states, exposure control).
docksight_add_qtest(tst_closed_loop SOURCES tst_closed_loop.cpp LIBRARIES docksight_test_sources TIMEOUT 600)
add_dependencies(tst_closed_loop docksight_detector_threshold docksight_detector_gradient docksight_identifier_geometry
  docksight_solver_watt_lsq)

# PipelineRunner's threads, signals and event history.
docksight_add_qtest(tst_pipeline_runner SOURCES tst_pipeline_runner.cpp LIBRARIES docksight_test_sources TIMEOUT 300)
add_dependencies(tst_pipeline_runner docksight_detector_threshold docksight_detector_gradient
  docksight_source_simulator docksight_solver_watt_lsq)

# Core and the console name no shipped plugin id and no LED id: plugins are known as data.
add_test(NAME check_no_plugin_names COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_no_plugin_names.sh ${PROJECT_SOURCE_DIR})

# Recording and replay through docksight-cli: same results on replay, SIGKILL mid-run, damage.
docksight_add_qtest(tst_recording SOURCES tst_recording.cpp TIMEOUT 600)
add_dependencies(tst_recording docksight-cli docksight_detector_threshold docksight_detector_gradient
  docksight_identifier_geometry docksight_solver_watt_lsq docksight_source_simulator docksight_source_sequence)
# Pose outputs: the udp output in a pipeline, and docksight-cli process --output udp received by
# docksight-cli listen.
docksight_add_qtest(tst_pose_output SOURCES tst_pose_output.cpp)
add_dependencies(tst_pose_output docksight-cli docksight_output_udp docksight_detector_threshold
  docksight_detector_gradient docksight_identifier_geometry docksight_solver_watt_lsq docksight_filter_kalman
  docksight_filter_ewma docksight_source_simulator)

# simulate --scenario checkerboard and calibrate --checkerboard through docksight-cli.
docksight_add_qtest(tst_cli_checkerboard SOURCES tst_cli_checkerboard.cpp TIMEOUT 300)
add_dependencies(tst_cli_checkerboard docksight-cli)

# docksight-cli study --slurm on a one-node Slurm cluster on 127.0.0.1 started and stopped by
# the test (scripts/slurm/): the job array's results equal a local run's trial for trial, and a
# cancelled task's trials are redone once on re-submission. Skipped (77) without the Slurm and
# munge packages. `ctest -L slurm` runs it alone.
add_executable(study_results_equal study_results_equal.cpp)
target_link_libraries(study_results_equal PRIVATE Qt6::Core)
set_target_properties(study_results_equal PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
docksight_set_warnings(study_results_equal)
add_dependencies(study_results_equal docksight-cli docksight_source_simulator docksight_detector_threshold
  docksight_detector_gradient docksight_identifier_geometry docksight_solver_watt_lsq docksight_filter_kalman
  docksight_filter_ewma)
add_test(NAME study_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_slurm.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Two slots: the array's tasks and the local run use both cores.
set_tests_properties(study_slurm PROPERTIES LABELS "slurm;study" SKIP_RETURN_CODE 77 TIMEOUT 900 PROCESSORS 2
  RESOURCE_LOCK local_slurm_cluster)
# study --slurm with stand-in sbatch, squeue and scontrol: the batch script, the submission, the
# errors and --wait, without a cluster.
docksight_add_qtest(tst_study_slurm_submit SOURCES tst_study_slurm_submit.cpp LABELS "slurm;study")
target_compile_definitions(tst_study_slurm_submit PRIVATE DOCKSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_study_slurm_submit docksight-cli)
# docksight-cli simulate --rig: one sequence per rig camera, each processable alone.
docksight_add_qtest(tst_cli_rig SOURCES tst_cli_rig.cpp TIMEOUT 300)
add_dependencies(tst_cli_rig docksight-cli docksight_detector_threshold docksight_detector_gradient
  docksight_identifier_geometry docksight_solver_watt_lsq docksight_source_sequence)
# docksight-cli codes: the printed flash code set, its JSON file and the refusals.
docksight_add_qtest(tst_cli_codes SOURCES tst_cli_codes.cpp LABELS identification)
add_dependencies(tst_cli_codes docksight-cli)
