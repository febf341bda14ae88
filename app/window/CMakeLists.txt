# The window app, the desktop's and the browser's alike: set-up and frames, the loops, commands
# and keys, the mouse, camera control, the help, the layout file and the CI modes. What
# differs between the two is their Host's (host.hpp): the desktop's is below, the browser's
# in app/web/.
add_library(gimbal_window STATIC
  camera_control.cpp
  commands.cpp
  frame_modes.cpp
  help.cpp
  input.cpp
  key_bindings.cpp
  layout.cpp
  loops.cpp
  recording.cpp
  window_app.cpp)
gimbal_room(gimbal_window window)
target_link_libraries(gimbal_window
  PUBLIC gimbal_core gimbal_frame gimbal_labs gimbal_render gimbal_scene gimbal_ui
  PRIVATE gimbal_files nlohmann_json::nlohmann_json)
if(EMSCRIPTEN)
  return()
endif()

# The desktop: its host (a GLFW window on the monitors), its session files (a folder) and
# runWindow.
target_sources(gimbal_window PRIVATE desktop_host.cpp session_files.cpp run_window.cpp)
target_link_libraries(gimbal_window PRIVATE gimbal_glad glfw)
