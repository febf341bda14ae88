# Pure rotation math on Eigen types. No GL here.
add_library(gimbal_core STATIC
  euler.cpp
  conventions.cpp
  quaternion.cpp
  kinematics.cpp
  attitude.cpp
  rate_comparison.cpp
  interpolation.cpp
  platform.cpp
  mount.cpp
  matrix.cpp
  gimbal_model.cpp
  turns.cpp)
# Included with their prefix, "core/euler.hpp" (cmake/Rooms.cmake).
gimbal_room(gimbal_core core)
target_link_libraries(gimbal_core PUBLIC Eigen3::Eigen)
