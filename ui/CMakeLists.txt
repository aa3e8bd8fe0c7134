# libdocksight_ui: the operator console's panels (Qt 6 Widgets, Qt Charts) and DockSight's own
# Qt 6 bridge to VTK 9.1 (vtkGenericOpenGLRenderWindow in a Qt OpenGL context). VTK's
# GUISupportQt is the Qt 5 module and is never linked. VTK headers stay in the .cpp files.
# Rooms: shell/ (the window, command line, status bar), session/ (the pipeline's threads and
# results reaching the views), video/ (the frame and its overlay), scene/ (the 3-D view),
# panels/ (tracker, exposure, parameters, pose plots). Public headers are in include/, those
# used only inside the library beside their sources.
add_library(docksight_ui SHARED
  src/panels/event_log_panel.cpp
  src/panels/exposure_panel.cpp
  src/panels/log_scale.cpp
  src/panels/manual_docking_panel.cpp
  src/panels/parameter_panel.cpp
  src/panels/parameter_variant.cpp
  src/panels/pose_plot_panel.cpp
  src/panels/recording_panel.cpp
  src/panels/replay_panel.cpp
  src/panels/state_timeline.cpp
  src/panels/state_timeline.hpp
  src/panels/tracker_panel.cpp
  src/scene/scene_panel.cpp
  src/scene/scene_view.cpp
  src/scene/vtk_render_widget.cpp
  src/session/alarm_conditions.cpp
  src/session/event_log.cpp
  src/session/pipeline_session.cpp
  src/session/recording_controller.cpp
  src/session/replay_controller.cpp
  src/session/session_configuration.cpp
  src/session/manual_docking_setup.cpp
  src/session/result_dispatcher.cpp
  src/session/result_summary.cpp
  src/shell/console_options.cpp
  src/shell/console_settings.cpp
  src/shell/health_bar.cpp
  src/shell/main_window.cpp
  src/shell/surface_format.cpp
  src/shell/window_capture.cpp
  src/video/frame_image.cpp
  src/video/ignore_mask.cpp
  src/video/overlay_painter.cpp
  src/video/overlay_painter.hpp
  src/video/video_panel.cpp
  src/video/video_view.cpp
  include/docksight/ui/panels/event_log_panel.hpp
  include/docksight/ui/panels/exposure_panel.hpp
  include/docksight/ui/panels/manual_docking_panel.hpp
  include/docksight/ui/panels/parameter_panel.hpp
  include/docksight/ui/panels/pose_plot_panel.hpp
  include/docksight/ui/panels/recording_panel.hpp
  include/docksight/ui/panels/replay_panel.hpp
  include/docksight/ui/panels/tracker_panel.hpp
  include/docksight/ui/scene/scene_panel.hpp
  include/docksight/ui/scene/scene_view.hpp
  include/docksight/ui/scene/vtk_render_widget.hpp
  include/docksight/ui/session/alarm_conditions.hpp
  include/docksight/ui/session/event_log.hpp
  include/docksight/ui/session/pipeline_session.hpp
  include/docksight/ui/session/recording_controller.hpp
  include/docksight/ui/session/replay_controller.hpp
  include/docksight/ui/session/session_configuration.hpp
  include/docksight/ui/session/manual_docking_setup.hpp
  include/docksight/ui/session/result_dispatcher.hpp
  include/docksight/ui/shell/console_settings.hpp
  include/docksight/ui/shell/health_bar.hpp
  include/docksight/ui/shell/main_window.hpp
  include/docksight/ui/video/video_panel.hpp
  include/docksight/ui/video/video_view.hpp
)
add_library(docksight::ui ALIAS docksight_ui)
set_target_properties(docksight_ui PROPERTIES AUTOMOC ON OUTPUT_NAME docksight_ui)
target_include_directories(docksight_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(docksight_ui
  PUBLIC docksight::core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts
  PRIVATE VTK::RenderingOpenGL2 VTK::RenderingCore VTK::FiltersSources VTK::RenderingFreeType
          VTK::CommonCore VTK::CommonDataModel)
# Not VTK::InteractionStyle: its link dependencies reach VTK::mpi, whose MPI::MPI_C target needs
# the C language this project does not enable, and the views do their own mouse handling.
# VTK's object factories (the OpenGL2 overrides of the rendering classes) register through
# generated autoinit code; without it vtkRenderer::New() has no OpenGL implementation.
vtk_module_autoinit(TARGETS docksight_ui MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
docksight_set_warnings(docksight_ui)
install(TARGETS docksight_ui LIBRARY DESTINATION lib)
