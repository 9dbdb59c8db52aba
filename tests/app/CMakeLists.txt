# End-to-end tests of the rinscal executable.
add_test(NAME app.version COMMAND rinscal --version)
set_tests_properties(app.version PROPERTIES
  PASS_REGULAR_EXPRESSION "rinscal [0-9]+\\.[0-9]+\\.[0-9]+\nrevision [^\n]+\nQt 5\\.15[^\n]*\nVTK 9\\.1[^\n]*\nQwt 6\\.1[^\n]*\nEigen 3\\.[0-9]+\\.[0-9]+\nSQLite 3\\.[0-9]+")

# --batch never needs a display: no DISPLAY, no QT_QPA_PLATFORM.
add_test(NAME app.batch_help_without_display
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=QT_QPA_PLATFORM --unset=WAYLAND_DISPLAY
          $<TARGET_FILE:rinscal> --batch --help)
set_tests_properties(app.batch_help_without_display PROPERTIES PASS_REGULAR_EXPRESSION "Exit codes:.*--batch")

add_test(NAME app.batch_without_job_is_bad_usage
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:rinscal> --batch)
set_tests_properties(app.batch_without_job_is_bad_usage PROPERTIES WILL_FAIL ON)

add_test(NAME app.unknown_option_is_bad_usage COMMAND rinscal --batch --no-such-option)
set_tests_properties(app.unknown_option_is_bad_usage PROPERTIES WILL_FAIL ON)

find_program(DPKG_DEB dpkg-deb)
if(DPKG_DEB)
  add_test(NAME installer.deb_unpacks_and_runs
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_deb.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(installer.deb_unpacks_and_runs PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endif()
