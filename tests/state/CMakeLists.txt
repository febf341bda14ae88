gimbal_gtest(state_tests cpu SOURCES state_test.cpp LIBS gimbal_labs gimbal_files gimbal_rotation_input)
gimbal_gtest(state_link_tests cpu SOURCES state_link_test.cpp LIBS gimbal_labs)
