# Google Benchmark, not a test: `make bench` runs it (its figures are in the README).
add_executable(gimbal-bench core_bench.cpp)
target_link_libraries(gimbal-bench PRIVATE gimbal_core benchmark::benchmark)
