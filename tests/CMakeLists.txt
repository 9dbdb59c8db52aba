# The sanitizer builds compile the tests' own code at this level
# (scripts/check-sanitizers.sh: -O1, a quarter faster to compile): their
# time goes into the libraries' loops, which keep the build type's.
set(RINSCAL_TEST_OPTIMISATION "" CACHE STRING "Optimisation of the test executables' own sources, e.g. -O1")
function(rinscal_test_optimisation name)
  if(RINSCAL_TEST_OPTIMISATION)
    target_compile_options(${name} PRIVATE ${RINSCAL_TEST_OPTIMISATION})
  endif()
endfunction()

# Every test links the libraries; none recompiles library sources.
function(rinscal_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  rinscal_warnings(${name})
  rinscal_test_optimisation(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(layers)
add_subdirectory(core)
add_subdirectory(db)
add_subdirectory(fuzz)
if(RINSCAL_BUILD_GUI)
  add_subdirectory(ui)
  add_subdirectory(app)
  add_subdirectory(i18n)
endif()
if(RINSCAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
