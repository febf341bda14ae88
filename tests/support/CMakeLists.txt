# Helpers shared by the tests that run the gimbal-lab executable.
add_library(gimbal_test_support STATIC run_command.cpp)
target_include_directories(gimbal_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
