find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE rinscal_core benchmark::benchmark)
rinscal_warnings(bench_core)

add_executable(rinscal-bench rinscal_bench.cpp thermal_study.cpp repeatability_study.cpp archive_study.cpp)
# The archive study runs the db layer and the archive browser (offscreen).
target_link_libraries(rinscal-bench PRIVATE rinscal_core rinscal_db rinscal_ui Qt5::Widgets)
target_compile_definitions(rinscal-bench PRIVATE RINSCAL_PG_CLUSTER="${PROJECT_SOURCE_DIR}/tests/db/pg_cluster.sh")
rinscal_warnings(rinscal-bench)
rinscal_qt_defaults(rinscal-bench)
target_include_directories(bench_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_include_directories(rinscal-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
