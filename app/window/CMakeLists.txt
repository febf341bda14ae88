# The interactive window: GLFW input, camera control, the sweep, the layout file, and the
# `window` command. Rendering is gimbal_render's, panels are gimbal_ui's.
find_package(glfw3 3.3 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(gimbal_window STATIC
  camera_control.cpp
  layout.cpp
  sweep.cpp
  window_app.cpp
  window_command.cpp)
target_include_directories(gimbal_window PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(gimbal_window
  PUBLIC gimbal_core gimbal_state gimbal_render gimbal_scene gimbal_ui
  PRIVATE gimbal_glad glfw CLI11::CLI11 nlohmann_json::nlohmann_json)
