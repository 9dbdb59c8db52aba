set(RINSCAL_SCREENSHOT_DIR ${CMAKE_BINARY_DIR}/screenshots)
file(MAKE_DIRECTORY ${RINSCAL_SCREENSHOT_DIR})
find_program(XVFB_RUN xvfb-run REQUIRED)

function(rinscal_qtest_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rinscal_ui Qt5::Test Qt5::Widgets)
  rinscal_warnings(${name})
  rinscal_qt_defaults(${name})
endfunction()

# Extra arguments: the test functions to run (all when none).
function(rinscal_qtest_add_offscreen name)
  add_test(NAME ${name}.offscreen COMMAND ${name} ${ARGN})
  set_tests_properties(${name}.offscreen PROPERTIES TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;RINSCAL_SCREENSHOT_DIR=${RINSCAL_SCREENSHOT_DIR};RINSCAL_SCREENSHOT_TAG=offscreen")
endfunction()

function(rinscal_qtest_add_xvfb name)
  add_test(NAME ${name}.xvfb COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${name}>)
  set_tests_properties(${name}.xvfb PROPERTIES TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;RINSCAL_SCREENSHOT_DIR=${RINSCAL_SCREENSHOT_DIR};RINSCAL_SCREENSHOT_TAG=xvfb")
endfunction()

# A Qt Test executable, run offscreen and, when it draws with OpenGL/VTK, under Xvfb.
function(rinscal_qtest name)
  rinscal_qtest_executable(${name} ${ARGN})
  rinscal_qtest_add_offscreen(${name})
  rinscal_qtest_add_xvfb(${name})
endfunction()

# Models and pure functions: no display, run once (offscreen).
function(rinscal_qtest_nodisplay name)
  rinscal_qtest_executable(${name} ${ARGN})
  rinscal_qtest_add_offscreen(${name})
endfunction()

# Renders with VTK: Xvfb only (Debian's VTK has no offscreen GL, docs/design.md §8).
function(rinscal_qtest_xvfb name)
  rinscal_qtest_executable(${name} ${ARGN})
  rinscal_qtest_add_xvfb(${name})
endfunction()

rinscal_qtest(test_main_window test_main_window.cpp)
# Path > Design...: the dialog end to end, with the gimbal view under Xvfb.
rinscal_qtest(test_path_design test_path_design.cpp)
rinscal_qtest_nodisplay(test_path_model test_path_model.cpp)
rinscal_qtest_xvfb(test_gimbal_view test_gimbal_view.cpp)

rinscal_qtest(test_convergence_plot test_convergence_plot.cpp)
# The device dock against rins-emulator on 127.0.0.1 (no OpenGL needed).
rinscal_qtest_nodisplay(test_device_panel test_device_panel.cpp)
target_compile_definitions(test_device_panel PRIVATE RINS_EMULATOR="$<TARGET_FILE:rins-emulator>")
add_dependencies(test_device_panel rins-emulator)
set_tests_properties(test_device_panel.offscreen PROPERTIES TIMEOUT 120)

# The calibration docks: runs from the GUI, cancel, event-loop latency,
# the archive browser over sessions written by the rinscal executable. Offscreen only.
rinscal_qtest_executable(test_calibration_gui test_calibration_gui.cpp)
if(RINSCAL_SANITIZE)
  # Under ThreadSanitizer (10-15x slower) only the functions that run the
  # calibration and log-loader threads; the rest is single-threaded widget code
  # that the plain build covers.
  rinscal_qtest_add_offscreen(test_calibration_gui
    runFromTheGuiCompletesAndIsArchived cancelInTheReversePassStopsAndArchivesAborted runOnTheOpenLog)
  set_tests_properties(test_calibration_gui.offscreen PROPERTIES TIMEOUT 900)
else()
  rinscal_qtest_add_offscreen(test_calibration_gui)
endif()
target_compile_definitions(test_calibration_gui PRIVATE RINSCAL_EXECUTABLE="$<TARGET_FILE:rinscal>")
add_dependencies(test_calibration_gui rinscal)
# Its event-loop latency bound (250 ms) is a wall-clock figure: run alone, not
# beside another test that takes the second core.
set_tests_properties(test_calibration_gui.offscreen PROPERTIES RUN_SERIAL TRUE)

# The verification dock: free navigation of a log on the worker
# thread, plots, figures, verdict, archive entry and report page; cancel.
rinscal_qtest_nodisplay(test_verification_view test_verification_view.cpp)
if(RINSCAL_SANITIZE)
  set_tests_properties(test_verification_view.offscreen PROPERTIES TIMEOUT 900)
endif()

# File > Import log...: the dialog driven by its form, the imported
# log calibrated against the native one, profiles, drops. Offscreen only.
rinscal_qtest_nodisplay(test_import_dialog test_import_dialog.cpp)
target_include_directories(test_import_dialog PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# The guard band in the Results verdict and the limits chooser, with a
# screenshot of the verdict and the report as PDF. Offscreen only.
rinscal_qtest_nodisplay(test_guard_band_view test_guard_band_view.cpp)

# The font of the views that line up columns where fontconfig's "monospace" is
# not fixed pitch (the test sets its own fonts.conf).
rinscal_qtest(test_fixed_pitch_font test_fixed_pitch_font.cpp)

# The archive browser's unit history and archive field, on the db
# tests' PostgreSQL server (the pg_server fixture), with sessions written by
# tests/db's archive writer. Offscreen only.
rinscal_qtest_nodisplay(test_unit_history test_unit_history.cpp)
target_compile_definitions(test_unit_history PRIVATE RINSCAL_ARCHIVE_WRITER="$<TARGET_FILE:rinscal_archive_writer>")
add_dependencies(test_unit_history rinscal_archive_writer)
set_tests_properties(test_unit_history.offscreen PROPERTIES FIXTURES_REQUIRED pg_server
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;RINSCAL_SCREENSHOT_DIR=${RINSCAL_SCREENSHOT_DIR};RINSCAL_SCREENSHOT_TAG=offscreen;RINSCAL_TEST_PG=${RINSCAL_TEST_PG_URL}")

# The archive browser over 450 sessions: the first page, more on scroll, the
# unit filter, the unit history read when its tab is shown. Offscreen only.
rinscal_qtest_nodisplay(test_archive_browser test_archive_browser.cpp)

# The window in Simplified Chinese: every string of the window and
# its docks, before and after a short calibration run, Chinese. Offscreen only.
rinscal_qtest_nodisplay(test_chinese test_chinese.cpp)

# The unit history against temperature and the thermal report, English and
# Chinese, over a campaign written into a station archive (no calibration).
# Offscreen only.
rinscal_qtest_nodisplay(test_thermal_view test_thermal_view.cpp)

# Session > Station settings...: the dialog by its form, the saved record, a
# run that archives the stand and flags an overdue certificate, the report's
# traceability page. Offscreen only.
rinscal_qtest_nodisplay(test_station_settings test_station_settings.cpp)
