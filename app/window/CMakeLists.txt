# The interactive window: GLFW input, keys, commands, camera control, session files and the
# layout file. Rendering is gimbal_render's, the labs gimbal_labs'.
add_library(gimbal_window STATIC
  app.cpp
  camera_control.cpp
  commands.cpp
  frame_modes.cpp
  help.cpp
  input.cpp
  key_bindings.cpp
  layout.cpp
  session_files.cpp
  window_app.cpp)
target_include_directories(gimbal_window PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(gimbal_window
  PUBLIC gimbal_core gimbal_labs gimbal_render gimbal_scene gimbal_ui
  PRIVATE gimbal_files gimbal_glad glfw nlohmann_json::nlohmann_json)
