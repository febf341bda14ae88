# The commands that print numbers or check files, run as real processes: `convert`,
# `simulate` and `lessons`, a file per subject.
set(convert_SOURCES convert_test.cpp convert_extreme_test.cpp)
set(simulate_SOURCES simulate_rates_test.cpp simulate_control_test.cpp
    simulate_interpolate_test.cpp simulate_platform_test.cpp simulate_bad_input_test.cpp)
set(lessons_SOURCES lessons_cli_test.cpp)
set(app_SOURCES app_cli_test.cpp)
foreach(suite convert simulate lessons app)
  gimbal_gtest(${suite}_cli_tests cpu SOURCES ${${suite}_SOURCES}
    LIBS gimbal_core gimbal_test_support nlohmann_json::nlohmann_json)
  target_compile_definitions(${suite}_cli_tests PRIVATE GIMBAL_LAB_EXE="$<TARGET_FILE:gimbal-lab>")
  add_dependencies(${suite}_cli_tests gimbal-lab)
endforeach()
target_compile_definitions(lessons_cli_tests PRIVATE LESSONS_DIR="${PROJECT_SOURCE_DIR}/assets/lessons")
target_compile_definitions(app_cli_tests PRIVATE GIMBAL_LAB_VERSION="${PROJECT_VERSION}")
