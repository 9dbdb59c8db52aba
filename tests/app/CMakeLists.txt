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

# Batch jobs. Short simulated sessions keep these to seconds.
add_test(NAME app.show_path_prints_table2_letters COMMAND rinscal --batch --show-path)
set_tests_properties(app.show_path_prints_table2_letters PROPERTIES
  PASS_REGULAR_EXPRESSION "   4     450.0  inner     \\+90.0       20.0         20.0       5.50       UWS\n.*  18    1710.0  outer     \\+90.0 .* ENU")

add_test(NAME app.batch_simulate_calibrate_score
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_batch.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/batch)
set_tests_properties(app.batch_simulate_calibrate_score PROPERTIES TIMEOUT 300)

# The guard band on an estimate near its change limit, k = 0, 1 and 2 (jq).
add_test(NAME app.batch_guard_band
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_guard_band.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/guard_band)
set_tests_properties(app.batch_guard_band PROPERTIES TIMEOUT 300)

# Traceability: --station-file good and bad, an overdue certificate flagged and
# rejected, the report's chain, --audit against the archive (jq, sqlite3, pdftotext).
add_test(NAME app.batch_traceability
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_traceability.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/traceability
          ${CMAKE_BINARY_DIR}/screenshots)
set_tests_properties(app.batch_traceability PROPERTIES TIMEOUT 300)

# The thermal fit over archived sessions at four temperatures (jq).
find_program(JQ jq REQUIRED)

# The control charts of --unit-history on a planted step (jq).
add_test(NAME app.batch_control_chart
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_control_chart.sh $<TARGET_FILE:rinscal>
          $<TARGET_FILE:rinscal_archive_writer> ${CMAKE_CURRENT_BINARY_DIR}/control_chart)
set_tests_properties(app.batch_control_chart PROPERTIES TIMEOUT 120)
add_test(NAME app.batch_thermal_fit
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_thermal_fit.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/thermal)
set_tests_properties(app.batch_thermal_fit PROPERTIES TIMEOUT 300)

# Acceptance limits, the PDF report (pdftotext, pdftoppm) and the archive comparison.
find_program(PDFTOTEXT pdftotext REQUIRED)
find_program(JQ jq REQUIRED)
add_test(NAME app.batch_report_acceptance
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_report.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/report
          ${CMAKE_BINARY_DIR}/screenshots)
set_tests_properties(app.batch_report_acceptance PROPERTIES TIMEOUT 300)

# Verification by free inertial navigation: figures, limits, archive, report page.
find_program(SQLITE3 sqlite3 REQUIRED)
add_test(NAME app.batch_verify
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_verify.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/verify
          ${CMAKE_BINARY_DIR}/screenshots $<TARGET_FILE:rins-emulator>)
set_tests_properties(app.batch_verify PROPERTIES TIMEOUT 300)

# --help lists the whole batch interface.
add_test(NAME app.batch_help_lists_the_batch_options COMMAND rinscal --batch --help)
set_tests_properties(app.batch_help_lists_the_batch_options PROPERTIES
  PASS_REGULAR_EXPRESSION "--simulate.*--scenario <FILE>.*--log <FILE>.*--import-profile <FILE>.*--gimbal-log <FILE>.*--path <FILE>.*--save-gimbal-log <FILE>.*--scheme <NAME>.*--rounds <N>.*--json <FILE>.*--history <FILE>.*--truth <FILE>.*--compensation <FILE>.*--report <FILE.pdf>.*--limits <FILE>.*--acceptance <FILE>.*--progress.*--quiet.*--db <FILE\\|URL>.*--station <NAME>.*--station-file <FILE>.*--unit <SERIAL>.*--operator <NAME>.*--list-sessions.*--db-push <FILE\\|URL>.*--unit-history <SERIAL>.*--audit")
# Device sessions against rins-emulator (docs/protocol.md): loopback and a pty
# only; each emulator is killed by the test and exits by itself when idle.
add_executable(test_device_session test_device_session.cpp)
target_link_libraries(test_device_session PRIVATE rinscal_device Qt5::Test)
target_include_directories(test_device_session PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_device_session PRIVATE RINS_EMULATOR="$<TARGET_FILE:rins-emulator>"
  RINSCAL_EXECUTABLE="$<TARGET_FILE:rinscal>")
add_dependencies(test_device_session rins-emulator rinscal)
rinscal_warnings(test_device_session)
rinscal_qt_defaults(test_device_session)
# Under a sanitizer a session may take 6 times longer (test_device_session.cpp, kSlowdown).
# QTest's own watchdog (300 s by default) must not cut those bounds short.
set(_device_timeout 150)
set(_qtest_timeout_ms 300000)
if(RINSCAL_SANITIZE)
  set(_device_timeout 900)
  set(_qtest_timeout_ms 850000)
endif()
foreach(fn tcpTable2Online ptyTable2 ptyHangupResumes ptyClosedForGoodAborts tcpFaults unitLostIsArchivedAsAborted diskFullAbortsTheSessionAndKeepsTheRecording
    calibrationFailingMidRecordingFailsTheSessionAtTheEnd
    faultsAreReproducible temperatureFollowsTheScenariosRamp endpointUrls)
  add_test(NAME device.${fn} COMMAND test_device_session ${fn})
  set_tests_properties(device.${fn} PROPERTIES TIMEOUT ${_device_timeout}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=${_qtest_timeout_ms}")
endforeach()

add_test(NAME app.batch_device_session
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_device_batch.sh $<TARGET_FILE:rinscal>
          $<TARGET_FILE:rins-emulator> ${CMAKE_CURRENT_BINARY_DIR}/device_batch)
set_tests_properties(app.batch_device_session PROPERTIES TIMEOUT 300)

# A unit reporting the serial "../../escaped/x": no path is built from it.
add_test(NAME app.hostile_names_build_no_paths
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile_names.sh $<TARGET_FILE:rinscal>
          $<TARGET_FILE:rins-emulator> ${CMAKE_CURRENT_BINARY_DIR}/hostile_names)
set_tests_properties(app.hostile_names_build_no_paths PROPERTIES TIMEOUT 180)

# The window is a module the executable loads (app/main.cpp): it opens and keeps
# running (killed by timeout, 124) instead of failing to load (exit 2).
add_test(NAME app.window_opens_from_its_module
  COMMAND bash -c "QT_QPA_PLATFORM=offscreen timeout 6 \"$0\" 2> window.err; rc=$?; cat window.err; [ $rc -eq 124 ] && ! grep -q 'cannot open the window' window.err"
          $<TARGET_FILE:rinscal>)
set_tests_properties(app.window_opens_from_its_module PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The batch mode's executable has no VTK and no widget code of the window among its libraries.
add_test(NAME layers.rinscal_executable_loads_no_vtk
  COMMAND bash -c "ldd \"$0\" > ldd.txt && ! grep -i vtk ldd.txt && grep -q libQt5Core ldd.txt" $<TARGET_FILE:rinscal>)
set_tests_properties(layers.rinscal_executable_loads_no_vtk PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Noise from the data: --allan against simulated truth, identified noise in the
# calibration, the consistency verdict, --settings and --noise errors.
add_test(NAME app.noise_identification
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_noise.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/noise)
set_tests_properties(app.noise_identification PROPERTIES TIMEOUT 300)

# The model check: a delayed-accelerometer log with the defaults and with the
# delay off (rejected in the output, the acceptance JSON and the report).
add_test(NAME app.model_check
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_model_check.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/model_check)
set_tests_properties(app.model_check PROPERTIES TIMEOUT 300)

# Import: the default session in three foreign layouts (rates with
# permuted axes and a decimal comma; pulses with a counter; NovAtel IMR with a
# 100 Hz gimbal log) reads back to the native samples and calibrates to the
# native estimates; profile and data errors name their field or line.
add_test(NAME app.import_foreign_layouts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_import.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/import)
set_tests_properties(app.import_foreign_layouts PROPERTIES TIMEOUT 900)

# The shared PostgreSQL archive from the command line, on the db tests' server
# (tests/db/CMakeLists.txt: the pg_server fixture).
find_program(PSQL psql REQUIRED)
add_test(NAME pg.app.archive_server
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_archive_server.sh $<TARGET_FILE:rinscal>
          $<TARGET_FILE:rinscal_archive_writer> ${CMAKE_CURRENT_BINARY_DIR}/archive_server)
set_tests_properties(pg.app.archive_server PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED pg_server
  ENVIRONMENT "RINSCAL_TEST_PG=${RINSCAL_TEST_PG_URL}")

# The acceptance report in Simplified Chinese: pdftotext, pdffonts.
find_program(PDFFONTS pdffonts REQUIRED)
add_test(NAME app.batch_report_zh_CN
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_report_zh.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/report_zh
          ${CMAKE_BINARY_DIR}/screenshots)
set_tests_properties(app.batch_report_zh_CN PROPERTIES TIMEOUT 120)

# Path design: --design-path for a length and the shortest, its bad
# input, and a designed path in a device session on the emulator.
add_test(NAME app.design_path
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_design_path.sh $<TARGET_FILE:rinscal>
          $<TARGET_FILE:rins-emulator> ${CMAKE_CURRENT_BINARY_DIR}/design)
set_tests_properties(app.design_path PROPERTIES TIMEOUT 600)

# Campaign planning: --design-campaign with a given path, its totals and its bad input.
add_test(NAME app.design_campaign
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_design_campaign.sh $<TARGET_FILE:rinscal>
          ${CMAKE_CURRENT_BINARY_DIR}/campaign)
set_tests_properties(app.design_campaign PROPERTIES TIMEOUT 60)

# A thermal model in use: --verify --thermal, --at-temperature, the thermal compensation.
add_test(NAME app.thermal_use
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_thermal_use.sh $<TARGET_FILE:rinscal>
          ${CMAKE_CURRENT_BINARY_DIR}/thermal_use)
set_tests_properties(app.thermal_use PROPERTIES TIMEOUT 120)

# The emulator's timed faults: which fires at which emulated time.
rinscal_gtest(test_fault_schedule test_fault_schedule.cpp)
target_link_libraries(test_fault_schedule PRIVATE rinscal_emulator)

# The fleet view: a lot of simulated units with one planted outlier, named by --fleet (jq, sqlite3).
add_test(NAME app.batch_fleet
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_fleet.sh $<TARGET_FILE:rinscal> ${CMAKE_CURRENT_BINARY_DIR}/fleet)
set_tests_properties(app.batch_fleet PROPERTIES TIMEOUT 300)
