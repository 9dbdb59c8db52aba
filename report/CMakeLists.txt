# The PDF acceptance report and the convergence plots it shares with the GUI:
# Qt GUI, Qwt (which brings Qt Widgets) and PrintSupport, no VTK, so the batch
# mode writes a report without the 3-D stack (tests/layers).
find_path(QWT_INCLUDE_DIR qwt_plot.h PATH_SUFFIXES qwt REQUIRED)
find_library(QWT_LIBRARY NAMES qwt-qt5 REQUIRED)
add_library(Qwt::Qwt UNKNOWN IMPORTED GLOBAL)
set_target_properties(Qwt::Qwt PROPERTIES
  IMPORTED_LOCATION ${QWT_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${QWT_INCLUDE_DIR})
# Qwt's headers need Qt Widgets on the include path and -fPIC from Qt's flags.
target_link_libraries(Qwt::Qwt INTERFACE Qt5::Widgets Qt5::Svg Qt5::PrintSupport)

# The translations of the window and the report (resources/translations),
# compiled by lrelease at build time and embedded here, the lowest layer that
# both the batch report and the window link (language.h).
set(RINSCAL_TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/rinscal_zh_CN.ts)
set(_qm_dir ${CMAKE_CURRENT_BINARY_DIR}/translations)
set_source_files_properties(${RINSCAL_TS_FILES} PROPERTIES OUTPUT_LOCATION ${_qm_dir})
qt_add_translation(RINSCAL_QM_FILES ${RINSCAL_TS_FILES})
set(_qrc_entries "")
foreach(qm IN LISTS RINSCAL_QM_FILES)
  get_filename_component(name ${qm} NAME)
  string(APPEND _qrc_entries "    <file>${name}</file>\n")
endforeach()
file(CONFIGURE OUTPUT ${_qm_dir}/rinscal_translations.qrc CONTENT
  "<RCC>\n  <qresource prefix=\"/translations\">\n${_qrc_entries}  </qresource>\n</RCC>\n")
qt_add_resources(RINSCAL_TRANSLATION_RESOURCES ${_qm_dir}/rinscal_translations.qrc)

add_library(rinscal_report STATIC
  include/rinscal/report/calibration_report.h
  include/rinscal/report/verification_report.h
  include/rinscal/report/unit_history_report.h
  src/pdf/page_document.h
  src/pdf/page_document.cpp
  src/pdf/value_text.h
  src/pdf/value_text.cpp
  src/pdf/calibration_report.cpp
  src/pdf/verification_report.cpp
  src/pdf/unit_history_report.cpp
  include/rinscal/report/calibration_text.h
  src/calibration_text.cpp
  include/rinscal/report/convergence_plot.h
  src/convergence_plot.cpp
  include/rinscal/report/verification_plot.h
  src/verification_plot.cpp
  include/rinscal/report/verification_text.h
  src/verification_text.cpp
  include/rinscal/report/allan_plot.h
  src/allan_plot.cpp
  include/rinscal/report/unit_history_plot.h
  src/unit_history_plot.cpp
  include/rinscal/report/fleet_plot.h
  src/fleet_plot.cpp
  src/session_points.h
  src/session_points.cpp
  include/rinscal/report/thermal_plot.h
  src/thermal_plot.cpp
  include/rinscal/report/thermal_report.h
  src/pdf/thermal_report.cpp
  include/rinscal/report/noise_text.h
  src/noise_text.cpp
  include/rinscal/report/library_versions.h
  src/library_versions.cpp
  include/rinscal/report/language.h
  src/language.cpp
  ${RINSCAL_TRANSLATION_RESOURCES}
)
target_include_directories(rinscal_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Public: convergence_plot.h derives from QwtPlot.
target_link_libraries(rinscal_report PUBLIC rinscal_db Qwt::Qwt Qt5::Gui)
set_source_files_properties(src/library_versions.cpp PROPERTIES
  COMPILE_DEFINITIONS RINSCAL_VTK_VERSION="${VTK_VERSION}")
rinscal_warnings(rinscal_report)
rinscal_qt_defaults(rinscal_report)
