# `gimbal-lab snapshot` run as a real process, and its images against screenshots/.
gimbal_gtest(snapshot_tests gl SOURCES snapshot_cli_test.cpp golden_test.cpp
  LIBS gimbal_test_support)
target_compile_definitions(snapshot_tests PRIVATE
  GIMBAL_LAB_EXE="$<TARGET_FILE:gimbal-lab>"
  GOLDEN_DIR="${PROJECT_SOURCE_DIR}/screenshots"
  GOLDEN_OUTPUT_DIR="${PROJECT_BINARY_DIR}/golden-failures")
add_dependencies(snapshot_tests gimbal-lab)

# Animated GIFs, decoded by giflib here and by PIL (gif_peer.py, Debian's python3-pil).
gimbal_gtest(gif_tests gl SOURCES gif_test.cpp
  LIBS gimbal_render gimbal_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(gif_tests PRIVATE
  GIMBAL_LAB_EXE="$<TARGET_FILE:gimbal-lab>"
  GIF_PEER="${CMAKE_CURRENT_SOURCE_DIR}/gif_peer.py")
add_dependencies(gif_tests gimbal-lab)
