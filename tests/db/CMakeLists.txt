# The db tests bring their own main (db_test_main.cpp): Qt SQL needs a QCoreApplication.
add_executable(test_db
  db_test_main.cpp
  test_sqlite_info.cpp
  test_archive.cpp
  test_archive_server.cpp
  test_crash_safety.cpp
  test_calibration_history.cpp
  test_archive_faults.cpp
  test_history_blob.cpp
  test_provenance.cpp
  test_fleet.cpp
)
find_package(SQLite3 REQUIRED)  # the lock test's second program uses SQLite directly
target_link_libraries(test_db PRIVATE rinscal_db GTest::gtest SQLite::SQLite3)
rinscal_warnings(test_db)
rinscal_test_optimisation(test_db)
rinscal_qt_defaults(test_db)
gtest_discover_tests(test_db DISCOVERY_TIMEOUT 60 TEST_FILTER "-ArchiveServer.*" PROPERTIES TIMEOUT 600)

# Child process of the crash-safety test: appends to a native log and the
# archive until it is killed.
add_executable(rinscal_crash_child crash_child.cpp)
# Child process of the server tests: a second station writing at the same time.
add_executable(rinscal_archive_writer archive_writer.cpp)
foreach(child rinscal_crash_child rinscal_archive_writer)
  target_link_libraries(${child} PRIVATE rinscal_db)
  rinscal_warnings(${child})
  rinscal_qt_defaults(${child})
  add_dependencies(test_db ${child})
endforeach()
target_compile_definitions(test_db PRIVATE RINSCAL_CRASH_CHILD="$<TARGET_FILE:rinscal_crash_child>"
  RINSCAL_ARCHIVE_WRITER="$<TARGET_FILE:rinscal_archive_writer>"
  RINSCAL_PG_CLUSTER="${CMAKE_CURRENT_SOURCE_DIR}/pg_cluster.sh")

# The archive tests again on a real PostgreSQL server: a throw-away cluster
# (pg_cluster.sh) started before them and stopped after them. Its folder is
# short (a Unix socket's path is at most 107 bytes) and this build's own.
string(MD5 build_hash "${CMAKE_BINARY_DIR}")
string(SUBSTRING "${build_hash}" 0 8 build_hash)
set(pg_dir "/tmp/rinscal-pg-${build_hash}")
add_test(NAME db.pg_server_start COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pg_cluster.sh start ${pg_dir})
add_test(NAME db.pg_server_stop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pg_cluster.sh stop ${pg_dir})
set_tests_properties(db.pg_server_start PROPERTIES FIXTURES_SETUP pg_server)
set_tests_properties(db.pg_server_stop PROPERTIES FIXTURES_CLEANUP pg_server)
set(RINSCAL_TEST_PG_URL "postgresql://rinscal@localhost:5433/postgres?host=${pg_dir}" CACHE INTERNAL "")
gtest_discover_tests(test_db DISCOVERY_TIMEOUT 60 TEST_PREFIX "pg." TEST_FILTER "ArchiveTest.*:FleetTest.*:CrashSafety.*:ArchiveServer.*"
  PROPERTIES TIMEOUT 600 ENVIRONMENT "RINSCAL_TEST_PG=${RINSCAL_TEST_PG_URL}" FIXTURES_REQUIRED pg_server)
