# The build a session archives beside the version: compiler and build type.
set(RINSCAL_BUILD "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}")
if(NOT CMAKE_BUILD_TYPE)
  set(RINSCAL_BUILD "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, no build type")
endif()
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rinscal/version.h @ONLY)

include(${PROJECT_SOURCE_DIR}/cmake/RinscalEmbed.cmake)
rinscal_embed(${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_resources.cpp
  paths/table2.json
  scenarios/default.json
  scenarios/verification.json
  scenarios/thermal-example.json
  limits/default.json
)

add_library(rinscal_core STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_resources.cpp
  # math/: rotations and units
  src/math/rotation.cpp
  # nav/: Earth model, IMU error model, strapdown navigation, alignment
  src/nav/earth.cpp
  src/nav/imu.cpp
  src/nav/strapdown.cpp
  src/nav/alignment.cpp
  src/nav/thermal.cpp
  src/nav/thermal_model.cpp
  # gimbal/: rotation paths and gimbal kinematics
  src/gimbal/path.cpp
  src/gimbal/gimbal.cpp
  # io/log/: IMU logs (native, CSV, NovAtel IMR, import profiles) and gimbal logs
  src/io/log/imu_log.cpp
  src/io/log/imu_csv.cpp
  src/io/log/native_log.cpp
  src/io/log/import_profile.cpp
  src/io/log/import_reader.cpp
  src/io/log/imr.cpp
  src/io/log/gimbal_log.cpp
  # io/document/: the JSON and text documents (parameter sets, settings, compensation, noise, campaign, station)
  src/io/document/document_file.cpp
  src/io/document/params_json.cpp
  src/io/document/errors_object.cpp
  src/io/document/settings_file.cpp
  src/io/document/compensation_file.cpp
  src/io/document/noise_file.cpp
  src/io/document/campaign_file.cpp
  src/io/document/thermal_file.cpp
  src/io/document/station_file.cpp
  # io/link/: the device link's wire protocol
  src/io/link/protocol.cpp
  # io/store/: the in-memory store of a session's samples
  src/io/store/sample_store.cpp
  # simulation/: the RINS simulator and scenarios
  src/simulation/simulator.cpp
  src/simulation/warm_up_drift.cpp
  src/simulation/base_vibration.cpp
  src/simulation/temperature_profile.cpp
  src/simulation/gimbal_errors.cpp
  src/simulation/scenario.cpp
  src/simulation/simulated_session.cpp
  # calibration/: the 39-state filter, the schemes, observability, acceptance
  src/calibration/calibration_filter.cpp
  src/calibration/calibrator.cpp
  src/calibration/gap_crossing.cpp
  src/calibration/observability.cpp
  src/calibration/path_design.cpp
  src/calibration/campaign.cpp
  src/calibration/acceptance.cpp
  src/calibration/control_chart.cpp
  src/calibration/unit_history.cpp
  src/calibration/fleet.cpp
  src/calibration/noise_identification.cpp
  src/calibration/model_check.cpp
  src/calibration/thermal_fit.cpp
  # verification/: free inertial navigation with a given calibration
  src/verification/consistency.cpp
  src/verification/free_navigation.cpp
  src/verification/parameter_influence.cpp
  src/verification/verifier.cpp
  # noise/: Allan deviation and the IEEE 952 noise terms
  src/noise/allan.cpp
)
target_include_directories(rinscal_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rinscal_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)
set_target_properties(rinscal_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
rinscal_warnings(rinscal_core)
