configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rinscal/version.h @ONLY)

include(${PROJECT_SOURCE_DIR}/cmake/RinscalEmbed.cmake)
rinscal_embed(${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_resources.cpp
  paths/table2.json
  scenarios/default.json
  limits/default.json
)

add_library(rinscal_core STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_resources.cpp
  src/rotation.cpp
  src/earth.cpp
  src/imu.cpp
  src/path.cpp
  src/gimbal.cpp
  src/simulator.cpp
  src/strapdown.cpp
  src/alignment.cpp
  src/calibration_filter.cpp
  src/calibrator.cpp
  src/sample_store.cpp
  src/document_file.cpp
  src/scenario.cpp
  src/simulated_session.cpp
  src/observability.cpp
  src/imu_log.cpp
  src/imu_csv.cpp
  src/native_log.cpp
  src/params_json.cpp
  src/compensation_file.cpp
  src/acceptance.cpp
  src/protocol.cpp
)
target_include_directories(rinscal_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rinscal_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)
set_target_properties(rinscal_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
rinscal_warnings(rinscal_core)
