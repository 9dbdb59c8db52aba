# Every test links the libraries; none recompiles library sources.
function(rinscal_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  rinscal_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(core)
add_subdirectory(db)
if(RINSCAL_BUILD_GUI)
  add_subdirectory(ui)
  add_subdirectory(app)
endif()
