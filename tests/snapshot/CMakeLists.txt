# `gimbal-lab snapshot` run as a real process, and its images against screenshots/.
add_executable(snapshot_tests snapshot_cli_test.cpp golden_test.cpp)
target_link_libraries(snapshot_tests PRIVATE gimbal_test_support GTest::gtest_main)
target_compile_definitions(snapshot_tests PRIVATE
  GIMBAL_LAB_EXE="$<TARGET_FILE:gimbal-lab>"
  GOLDEN_DIR="${PROJECT_SOURCE_DIR}/screenshots"
  GOLDEN_OUTPUT_DIR="${PROJECT_BINARY_DIR}/golden-failures")
add_dependencies(snapshot_tests gimbal-lab)
gtest_discover_tests(snapshot_tests)
