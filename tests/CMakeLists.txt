find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(state)
add_subdirectory(cli)
add_subdirectory(bench)
