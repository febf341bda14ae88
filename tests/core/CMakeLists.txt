gimbal_gtest(gimbal_core_tests cpu
  SOURCES euler_test.cpp quaternion_test.cpp kinematics_test.cpp attitude_test.cpp
          rate_comparison_test.cpp mount_test.cpp conventions_test.cpp
          interpolation_test.cpp platform_test.cpp turns_test.cpp
  LIBS gimbal_core)
