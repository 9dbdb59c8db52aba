# The workstation window, one folder per feature (docs/design.md §2).
add_library(rinscal_ui STATIC
  # common/: what several features share: work off the GUI thread, the font of aligned columns, a dock's form
  include/rinscal/ui/common/worker_thread.h
  include/rinscal/ui/common/fixed_pitch_font.h
  src/common/fixed_pitch_font.cpp
  include/rinscal/ui/common/form_scroll_area.h
  src/common/form_scroll_area.cpp
  # window/: the main window, its menus and docks, dialogs, the station settings, library versions
  include/rinscal/ui/window/main_window.h
  include/rinscal/ui/window/dialog_provider.h
  src/window/main_window.cpp
  src/window/dialog_provider.cpp
  src/window/prepare_application.cpp
  include/rinscal/ui/window/recent_files.h
  src/window/recent_files.cpp
  include/rinscal/ui/window/station_dialog.h
  src/window/station_dialog.cpp
  # path/: the rotation path editor and the observability of a path
  include/rinscal/ui/path/path_editor.h
  include/rinscal/ui/path/path_table_model.h
  include/rinscal/ui/path/observability_panel.h
  include/rinscal/ui/path/path_design_dialog.h
  src/path/path_editor.cpp
  src/path/path_table_model.cpp
  src/path/observability_panel.cpp
  src/path/path_design_dialog.cpp
  # gimbal/: the VTK 3-D gimbal view and its playback along the path
  include/rinscal/ui/gimbal/gimbal_scene.h
  include/rinscal/ui/gimbal/gimbal_view.h
  include/rinscal/ui/gimbal/playback_controller.h
  src/gimbal/gimbal_scene.cpp
  src/gimbal/gimbal_view.cpp
  src/gimbal/playback_controller.cpp
  # calibration/: opening a log, the run in a worker thread, live plots, results
  include/rinscal/ui/calibration/calibration_panel.h
  include/rinscal/ui/calibration/calibration_run.h
  include/rinscal/ui/calibration/calibration_workbench.h
  include/rinscal/ui/calibration/convergence_view.h
  include/rinscal/ui/calibration/log_loader.h
  include/rinscal/ui/calibration/results_view.h
  src/calibration/calibration_panel.cpp
  src/calibration/calibration_run.cpp
  src/calibration/calibration_workbench.cpp
  include/rinscal/ui/calibration/limits_chooser.h
  src/calibration/limits_chooser.cpp
  src/calibration/convergence_view.cpp
  src/calibration/log_loader.cpp
  src/calibration/results_view.cpp
  # noise/: the open log's noise (Allan deviation and fitted terms) on a worker thread
  include/rinscal/ui/noise/allan_view.h
  include/rinscal/ui/noise/noise_analysis.h
  src/noise/allan_view.cpp
  src/noise/noise_analysis.cpp
  # verification/: free navigation with a calibration's parameters, on a worker thread
  include/rinscal/ui/verification/verification_run.h
  include/rinscal/ui/verification/verification_view.h
  src/verification/verification_run.cpp
  src/verification/verification_view.cpp
  # import/: File > Import log..., the mapping form, its validation and preview (core's parser and reader)
  include/rinscal/ui/import/import_dialog.h
  include/rinscal/ui/import/import_form.h
  include/rinscal/ui/import/import_preview.h
  include/rinscal/ui/import/preview_plot.h
  src/import/import_dialog.cpp
  src/import/import_form.cpp
  src/import/import_preview.cpp
  src/import/preview_plot.cpp
  # device/: the device dock (the link itself is rinscal_device)
  include/rinscal/ui/device/device_panel.h
  src/device/device_panel.cpp
  # archive/: the archive browser
  include/rinscal/ui/archive/archive_browser.h
  src/archive/archive_browser.cpp
  include/rinscal/ui/archive/unit_history_view.h
  src/archive/unit_history_view.cpp
  include/rinscal/ui/archive/fleet_view.h
  src/archive/fleet_view.cpp
  ${PROJECT_SOURCE_DIR}/resources/rinscal.qrc
)
target_include_directories(rinscal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rinscal_ui
  PUBLIC rinscal_device rinscal_report rinscal_db Qt5::Widgets
  PRIVATE ${VTK_LIBRARIES} Qt5::OpenGL)
set_target_properties(rinscal_ui PROPERTIES AUTORCC ON)
rinscal_warnings(rinscal_ui)
rinscal_qt_defaults(rinscal_ui)
vtk_module_autoinit(TARGETS rinscal_ui MODULES ${VTK_LIBRARIES})
