rinscal_gtest(test_core
  test_rotation.cpp
  test_earth_gimbal.cpp
  test_path.cpp
  test_navigation.cpp
  test_simulator.cpp
  test_calibrator.cpp
  test_gap_crossing.cpp
  test_observability.cpp
  test_path_design.cpp
  test_faults.cpp
  test_imu_csv.cpp
  test_native_log.cpp
  test_log_reader.cpp
  test_import.cpp
  test_params_json.cpp
  test_settings_file.cpp
  test_compensation_file.cpp
  test_acceptance.cpp
  test_unit_history.cpp
  test_protocol.cpp
  test_allan.cpp
  test_noise_identification.cpp
  test_verification.cpp
)
target_link_libraries(test_core PRIVATE rinscal_core ZLIB::ZLIB)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
