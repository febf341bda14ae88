# Meshes, models and the two scene builders: plain CPU data for the renderer.
add_library(gimbal_scene STATIC
  meshes.cpp
  models.cpp
  build.cpp)
target_include_directories(gimbal_scene PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(gimbal_scene PUBLIC gimbal_core Eigen3::Eigen)
