# Unit tests of the foundation types and formats.
docksight_add_qtest(tst_pose SOURCES tst_pose.cpp)
docksight_add_qtest(tst_camera_model SOURCES tst_camera_model.cpp)
docksight_add_qtest(tst_parameters SOURCES tst_parameters.cpp)
docksight_add_qtest(tst_model_files SOURCES tst_model_files.cpp)
docksight_add_qtest(tst_rig_file SOURCES tst_rig_file.cpp)
docksight_add_qtest(tst_sequence SOURCES tst_sequence.cpp)
docksight_add_qtest(tst_config SOURCES tst_config.cpp)
docksight_add_qtest(tst_output_file SOURCES tst_output_file.cpp)
docksight_add_qtest(tst_results_csv SOURCES tst_results_csv.cpp)
docksight_add_qtest(tst_plugin_registry SOURCES tst_plugin_registry.cpp)
target_compile_definitions(tst_plugin_registry PRIVATE
  DOCKSIGHT_FIXTURE_PLUGIN_DIR="${DOCKSIGHT_FIXTURE_PLUGIN_DIR}")
add_dependencies(tst_plugin_registry docksight_fixture_plugins)
docksight_add_qtest(tst_recording_writer SOURCES tst_recording_writer.cpp)
docksight_add_qtest(tst_results_comparison SOURCES tst_results_comparison.cpp)
docksight_add_qtest(tst_replay_difference SOURCES tst_replay_difference.cpp)
# The pose datagram; it also reads the fuzz seeds written from README's byte layout.
docksight_add_qtest(tst_pose_datagram SOURCES tst_pose_datagram.cpp)
target_compile_definitions(tst_pose_datagram PRIVATE
  DOCKSIGHT_POSE_DATAGRAM_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/pose_datagram")
