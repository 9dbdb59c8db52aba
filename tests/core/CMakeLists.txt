# One executable; the sources by the core group they test. Under
# ThreadSanitizer only the threaded tests run (scripts/check-sanitizers.sh:
# online calibration, random cancels, the designer's threaded scoring), and
# only their files are built.
if(RINSCAL_SANITIZE STREQUAL "thread")
  rinscal_gtest(test_core calibration/test_calibrator.cpp calibration/test_faults.cpp
                calibration/test_path_design.cpp)
else()
rinscal_gtest(test_core
  math/test_rotation.cpp
  nav/test_earth_gimbal.cpp
  nav/test_navigation.cpp
  nav/test_thermal.cpp
  gimbal/test_path.cpp
  simulation/test_simulator.cpp
  simulation/test_thermal_simulation.cpp
  calibration/test_calibrator.cpp
  calibration/test_bias_temperature.cpp
  calibration/test_gap_crossing.cpp
  calibration/test_observability.cpp
  calibration/test_path_design.cpp
  calibration/test_campaign.cpp
  calibration/test_faults.cpp
  calibration/test_acceptance.cpp
  calibration/test_control_chart.cpp
  calibration/test_unit_history.cpp
  calibration/test_fleet.cpp
  calibration/test_thermal_fit.cpp
  calibration/test_noise_identification.cpp
  io/test_imu_csv.cpp
  io/test_native_log.cpp
  io/test_log_reader.cpp
  io/test_import.cpp
  io/test_params_json.cpp
  io/test_settings_file.cpp
  io/test_compensation_file.cpp
  io/test_thermal_file.cpp
  io/test_station_file.cpp
  io/test_protocol.cpp
  io/test_sample_store.cpp
  noise/test_allan.cpp
  verification/test_verification.cpp
  verification/test_verification_uncertainty.cpp
)
endif()
target_link_libraries(test_core PRIVATE rinscal_core ZLIB::ZLIB)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
