rinscal_gtest(test_core
  test_rotation.cpp
  test_path.cpp
  test_navigation.cpp
  test_simulator.cpp
  test_calibrator.cpp
)
target_link_libraries(test_core PRIVATE rinscal_core)
