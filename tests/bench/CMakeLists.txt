find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE rinscal_core benchmark::benchmark)
rinscal_warnings(bench_core)

add_executable(rinscal-bench rinscal_bench.cpp)
target_link_libraries(rinscal-bench PRIVATE rinscal_core)
rinscal_warnings(rinscal-bench)
