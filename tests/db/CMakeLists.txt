# The db tests bring their own main (db_test_main.cpp): Qt SQL needs a QCoreApplication.
add_executable(test_db
  db_test_main.cpp
  test_sqlite_info.cpp
  test_archive.cpp
  test_crash_safety.cpp
  test_calibration_history.cpp
  test_archive_faults.cpp
)
find_package(SQLite3 REQUIRED)  # the lock test's second program uses SQLite directly
target_link_libraries(test_db PRIVATE rinscal_db GTest::gtest SQLite::SQLite3)
rinscal_warnings(test_db)
rinscal_qt_defaults(test_db)
gtest_discover_tests(test_db DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Child process of the crash-safety test: appends to a native log and the
# archive until it is killed.
add_executable(rinscal_crash_child crash_child.cpp)
target_link_libraries(rinscal_crash_child PRIVATE rinscal_db)
rinscal_warnings(rinscal_crash_child)
rinscal_qt_defaults(rinscal_crash_child)
add_dependencies(test_db rinscal_crash_child)
target_compile_definitions(test_db PRIVATE RINSCAL_CRASH_CHILD="$<TARGET_FILE:rinscal_crash_child>")
