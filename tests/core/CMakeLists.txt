# One executable; the sources by the core group they test.
rinscal_gtest(test_core
  math/test_rotation.cpp
  nav/test_earth_gimbal.cpp
  nav/test_navigation.cpp
  gimbal/test_path.cpp
  simulation/test_simulator.cpp
  calibration/test_calibrator.cpp
  calibration/test_gap_crossing.cpp
  calibration/test_observability.cpp
  calibration/test_path_design.cpp
  calibration/test_faults.cpp
  calibration/test_acceptance.cpp
  calibration/test_unit_history.cpp
  calibration/test_noise_identification.cpp
  io/test_imu_csv.cpp
  io/test_native_log.cpp
  io/test_log_reader.cpp
  io/test_import.cpp
  io/test_params_json.cpp
  io/test_settings_file.cpp
  io/test_compensation_file.cpp
  io/test_protocol.cpp
  noise/test_allan.cpp
  verification/test_verification.cpp
)
target_link_libraries(test_core PRIVATE rinscal_core ZLIB::ZLIB)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
