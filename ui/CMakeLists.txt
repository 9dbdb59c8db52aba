find_path(QWT_INCLUDE_DIR qwt_plot.h PATH_SUFFIXES qwt REQUIRED)
find_library(QWT_LIBRARY NAMES qwt-qt5 REQUIRED)
add_library(Qwt::Qwt UNKNOWN IMPORTED)
set_target_properties(Qwt::Qwt PROPERTIES
  IMPORTED_LOCATION ${QWT_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${QWT_INCLUDE_DIR})
# Qwt's headers need Qt Widgets on the include path and -fPIC from Qt's flags.
target_link_libraries(Qwt::Qwt INTERFACE Qt5::Widgets Qt5::Svg Qt5::PrintSupport)

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonComputationalGeometry
  FiltersSources FiltersCore RenderingCore RenderingOpenGL2 RenderingFreeType
  RenderingAnnotation InteractionStyle GUISupportQt IOImage)

add_library(rinscal_ui STATIC
  include/rinscal/ui/device_link.h
  include/rinscal/ui/device_panel.h
  include/rinscal/ui/device_session.h
  include/rinscal/ui/dialog_provider.h
  include/rinscal/ui/gimbal_scene.h
  include/rinscal/ui/gimbal_view.h
  include/rinscal/ui/log_loader.h
  include/rinscal/ui/main_window.h
  include/rinscal/ui/observability_panel.h
  include/rinscal/ui/path_editor.h
  include/rinscal/ui/path_table_model.h
  include/rinscal/ui/playback_controller.h
  src/device_link.cpp
  src/device_panel.cpp
  src/device_session.cpp
  src/dialog_provider.cpp
  src/session_support.cpp
  include/rinscal/ui/session_support.h
  src/gimbal_scene.cpp
  src/gimbal_view.cpp
  src/log_loader.cpp
  src/main_window.cpp
  src/observability_panel.cpp
  src/path_editor.cpp
  src/path_table_model.cpp
  src/playback_controller.cpp
  src/library_versions.cpp
  ${PROJECT_SOURCE_DIR}/resources/rinscal.qrc
)
target_include_directories(rinscal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rinscal_ui
  PUBLIC rinscal_db Qt5::Widgets Qt5::Network Qt5::SerialPort
  PRIVATE Qwt::Qwt ${VTK_LIBRARIES} Qt5::OpenGL)
set_target_properties(rinscal_ui PROPERTIES AUTORCC ON)
rinscal_warnings(rinscal_ui)
rinscal_qt_defaults(rinscal_ui)
vtk_module_autoinit(TARGETS rinscal_ui MODULES ${VTK_LIBRARIES})

# The acceptance report and the convergence plots (batch --report, later the GUI).
target_sources(rinscal_ui PRIVATE
  include/rinscal/ui/convergence_plot.h
  src/convergence_plot.cpp
  include/rinscal/ui/report.h
  src/report.cpp
)

# Calibration runs in the GUI (issue 8): worker thread, panel, live plots, results, archive browser.
target_sources(rinscal_ui PRIVATE
  include/rinscal/ui/archive_browser.h
  include/rinscal/ui/calibration_panel.h
  include/rinscal/ui/calibration_run.h
  include/rinscal/ui/worker_thread.h
  include/rinscal/ui/calibration_workbench.h
  include/rinscal/ui/convergence_view.h
  include/rinscal/ui/results_view.h
  src/archive_browser.cpp
  src/calibration_panel.cpp
  src/calibration_run.cpp
  src/calibration_workbench.cpp
  src/convergence_view.cpp
  src/results_view.cpp
)
