# The UI state and its JSON file format, shared by the commands and the window.
add_library(gimbal_state STATIC state_json.cpp atomic_file.cpp)
target_include_directories(gimbal_state PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gimbal_state PUBLIC gimbal_core PRIVATE nlohmann_json::nlohmann_json)

add_executable(gimbal-lab
  main.cpp
  cli/convert.cpp
  cli/numbers.cpp)
target_include_directories(gimbal-lab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gimbal-lab PRIVATE gimbal_core gimbal_state CLI11::CLI11 nlohmann_json::nlohmann_json)
# The executable lands at build/gimbal-lab, where the Makefile and README say it is.
set_target_properties(gimbal-lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
