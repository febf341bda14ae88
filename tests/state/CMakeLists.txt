add_executable(state_tests state_test.cpp)
target_link_libraries(state_tests PRIVATE gimbal_state GTest::gtest_main)
gtest_discover_tests(state_tests)
