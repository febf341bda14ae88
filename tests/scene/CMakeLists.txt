# Meshes, models, the labs' scene builders and panels, on the CPU only (no GL context).
gimbal_gtest(scene_tests cpu
  SOURCES meshes_test.cpp models_test.cpp gunner_scene_test.cpp gimbal_scene_test.cpp
          panels_test.cpp plot_test.cpp layout_test.cpp palette_test.cpp
  LIBS gimbal_scene gimbal_labs gimbal_render)
target_include_directories(scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
