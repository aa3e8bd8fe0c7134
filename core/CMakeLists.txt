# libdocksight_core: types, formats, plugin registry and the per-frame algorithms.
# Qt Core, OpenCV (core, imgproc, imgcodecs) and Eigen; no widgets, no VTK.
add_library(docksight_core SHARED
  src/camera_model.cpp
  src/camera_model_tilted_port.cpp
  src/calibration/checkerboard_calibration.cpp
  src/calibration/checkerboard_corners.cpp
  src/calibration/checkerboard_pattern.cpp
  src/calibration/checkerboard_views.cpp
  src/calibration/pinhole_fit.cpp
  src/calibration/refractive_fit.cpp
  src/camera_uncertainty.cpp
  src/config.cpp
  src/cli_options.cpp
  src/detection.cpp
  src/frame.cpp
  src/frame_result.cpp
  src/parameters.cpp
  src/plugin_registry.cpp
  src/pose.cpp
  src/source_health.cpp
  src/stop_signals.cpp
  src/tracker_state.cpp
  src/uuv_model.cpp
  src/docking/docking_envelope.cpp
  src/docking/manual_run_summary.cpp
  src/docking/pilot_commands.cpp
  src/identification/flash_codes.cpp
  src/io/csv.cpp
  src/io/json_file.cpp
  src/io/model_files.cpp
  src/io/rig_file.cpp
  src/io/output_file.cpp
  src/io/recording_description.cpp
  src/io/recording_writer.cpp
  src/io/recorded_results.cpp
  src/io/replay_difference.cpp
  src/io/results_comparison.cpp
  src/io/sequence.cpp
  src/io/truth_csv.cpp
  src/io/results_csv.cpp
  src/io/pose_datagram.cpp
  src/pipeline/detection_stage.cpp
  src/pipeline/filter_stage.cpp
  src/pipeline/identification_stage.cpp
  src/pipeline/led_search.cpp
  src/pipeline/output_stage.cpp
  src/pipeline/parameter_owner_table.cpp
  src/pipeline/pipeline.cpp
  src/pipeline/pipeline_create.cpp
  src/pipeline/pipeline_runner.cpp
  src/pipeline/pipeline_settings.cpp
  src/pipeline/pixel_noise_scale.cpp
  src/pipeline/rig_fusion.cpp
  src/pipeline/solver_stage.cpp
  include/docksight/pipeline/pipeline_runner.hpp
)
add_library(docksight::core ALIAS docksight_core)
set_target_properties(docksight_core PROPERTIES AUTOMOC ON)

target_include_directories(docksight_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(docksight_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(docksight_core PUBLIC
  Qt6::Core
  opencv_core opencv_imgproc opencv_imgcodecs
  Eigen3::Eigen)
# The checkerboard calibration's corner finder and pinhole fit (calib3d, never highgui).
target_link_libraries(docksight_core PRIVATE opencv_calib3d)
target_compile_definitions(docksight_core
  PRIVATE DOCKSIGHT_SOURCE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
          DOCKSIGHT_PLUGIN_SUBDIR="${DOCKSIGHT_PLUGIN_SUBDIR}"
          DOCKSIGHT_VERSION="${PROJECT_VERSION}"
  PUBLIC QT_NO_KEYWORDS)
docksight_set_warnings(docksight_core)
set_target_properties(docksight_core PROPERTIES OUTPUT_NAME docksight_core)
install(TARGETS docksight_core LIBRARY DESTINATION lib)

# Each area lists its own sources.
add_subdirectory(src/simulator)
add_subdirectory(src/detection)
add_subdirectory(src/pose)
add_subdirectory(src/tracking)
add_subdirectory(src/calibration)
add_subdirectory(src/study)
