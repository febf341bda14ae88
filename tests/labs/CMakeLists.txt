# A lab from the test directory, added as docs/architecture.md says (throwaway/).
add_library(gimbal_throwaway_lab STATIC throwaway/throwaway_lab.cpp)
target_include_directories(gimbal_throwaway_lab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gimbal_throwaway_lab PUBLIC gimbal_labs)

# The labs through their interface and registry, the try-to-aim model, the gimbal's model,
# the labs' runs, state and scenes, and a new lab added from outside app/labs/; no GL.
gimbal_gtest(labs_tests cpu
  SOURCES labs_test.cpp aim_exercise_test.cpp gimbal_model_test.cpp rates_lab_test.cpp
          control_lab_test.cpp lessons_test.cpp interpolate_lab_test.cpp platform_lab_test.cpp
          new_lab_test.cpp finite_numbers_test.cpp lesson_file_test.cpp gimbal_turns_test.cpp
          notes_on_screen_test.cpp gimbal_grab_test.cpp gun_grab_test.cpp
          spoken_test.cpp
  LIBS gimbal_labs gimbal_throwaway_lab)
target_compile_definitions(labs_tests PRIVATE
  THROWAWAY_LESSONS="${CMAKE_CURRENT_SOURCE_DIR}/throwaway/throwaway.toml"
  LESSONS_DIR="${PROJECT_SOURCE_DIR}/assets/lessons")
# The shipped lesson files as compiled in (app/CMakeLists.txt embeds them).
target_include_directories(labs_tests PRIVATE ${PROJECT_BINARY_DIR}/app/generated)
