# Meshes, models, scene builders and panels, on the CPU only (no GL context).
add_executable(scene_tests
  meshes_test.cpp
  models_test.cpp
  gunner_scene_test.cpp
  gimbal_scene_test.cpp
  panels_test.cpp)
target_link_libraries(scene_tests PRIVATE gimbal_scene gimbal_ui GTest::gtest_main)
target_include_directories(scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(scene_tests)
