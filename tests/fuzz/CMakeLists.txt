# One source per parser, each defining LLVMFuzzerTestOneInput. With
# RINSCAL_FUZZ (clang) they link libFuzzer's main; otherwise replay_main.cpp,
# and CTest replays the committed corpus (tests/fuzz/corpus/<name>/) through
# each, so every crash reproducer added there stays a regression test.
set(RINSCAL_FUZZ_TARGETS fuzz_imu_csv fuzz_native_log fuzz_params_json fuzz_path_json fuzz_scenario_json
    fuzz_limits_json fuzz_settings_json fuzz_protocol fuzz_import_profile fuzz_imr fuzz_thermal_json
    fuzz_compensation fuzz_station_json)
foreach(name IN LISTS RINSCAL_FUZZ_TARGETS)
  if(RINSCAL_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${name}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay.${name} COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs")
  endif()
  target_link_libraries(${name} PRIVATE rinscal_core)
  rinscal_warnings(${name})
endforeach()
