# embed_files(<base path> <c++ namespace> [TABLE] <files...>): generates <base>.hpp/.cpp
# holding the files' text (app/embed_files.cmake), so the executable runs from any
# directory. TABLE adds a {name, text} table of all the files.
function(embed_files base namespace)
  cmake_parse_arguments(EMBED "TABLE" "" "" ${ARGN})
  add_custom_command(
    OUTPUT ${base}.hpp ${base}.cpp
    COMMAND ${CMAKE_COMMAND} -DOUT=${base} -DNAMESPACE=${namespace} -DTABLE=${EMBED_TABLE}
            "-DFILES=${EMBED_UNPARSED_ARGUMENTS}"
            -P ${PROJECT_SOURCE_DIR}/app/embed_files.cmake
    DEPENDS ${EMBED_UNPARSED_ARGUMENTS} ${PROJECT_SOURCE_DIR}/app/embed_files.cmake
    COMMENT "Embedding ${namespace}"
    VERBATIM)
endfunction()

# Whole-or-absent files: the state, layout and PNG writers share them.
add_library(gimbal_files STATIC files/atomic_file.cpp)
gimbal_room(gimbal_files files)
# Untrusted text made safe to echo in a one-line message.
add_library(gimbal_text STATIC text/printable.cpp text/number_text.cpp)
gimbal_room(gimbal_text text)

# Rotations typed by a person, checked and repaired the same way everywhere.
add_library(gimbal_rotation_input STATIC rotation_input/rotation_input.cpp)
gimbal_room(gimbal_rotation_input rotation_input)
target_link_libraries(gimbal_rotation_input PUBLIC gimbal_core PRIVATE gimbal_text)

add_subdirectory(scene)
add_subdirectory(ui)
add_subdirectory(render)

# The labs (app/labs/<name>/: state section, scene, panel, camera, sweep, stepping,
# lessons), their registry, and the state file with its presets.
file(GLOB PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/presets/*.json)
set(PRESETS_BASE ${CMAKE_CURRENT_BINARY_DIR}/generated/presets_data)
embed_files(${PRESETS_BASE} gimbal::presets TABLE ${PRESET_FILES})
file(GLOB_RECURSE LAB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/labs/*.cpp)
# The shipped lesson chapters (docs/lessons.md), compiled in like the presets.
file(GLOB LESSON_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/lessons/*.toml)
set(LESSONS_BASE ${CMAKE_CURRENT_BINARY_DIR}/generated/lessons_data)
embed_files(${LESSONS_BASE} gimbal::lessons_data TABLE ${LESSON_FILES})
add_library(gimbal_state STATIC
  state/camera_limits.cpp
  state/json_fields.cpp
  state/presets.cpp
  ${PRESETS_BASE}.cpp)
gimbal_room(gimbal_state state)
target_include_directories(gimbal_state PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gimbal_state
  PUBLIC gimbal_core gimbal_scene gimbal_text nlohmann_json::nlohmann_json
  PRIVATE gimbal_rotation_input)
add_library(gimbal_labs STATIC ${LAB_SOURCES} ${LESSONS_BASE}.cpp)
gimbal_room(gimbal_labs labs)
target_include_directories(gimbal_labs PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gimbal_labs
  PUBLIC gimbal_core gimbal_state gimbal_scene gimbal_ui gimbal_text nlohmann_json::nlohmann_json
  PRIVATE gimbal_files tomlplusplus::tomlplusplus)

# One frame, composed the same way for the window, the browser and snapshot.
add_library(gimbal_frame STATIC frame/frame_composer.cpp)
gimbal_room(gimbal_frame frame)
target_link_libraries(gimbal_frame PUBLIC gimbal_labs gimbal_render gimbal_scene gimbal_ui)

# The window app; then the browser's page (make web) or the desktop's executable.
add_subdirectory(window)
if(EMSCRIPTEN)
  add_subdirectory(web)
  return()
endif()

# The subcommands, and the executable that runs them.
add_library(gimbal_cli STATIC
  cli/convert.cpp
  cli/lessons_command.cpp
  cli/numbers.cpp
  cli/output.cpp
  cli/simulate/control.cpp
  cli/simulate/inputs.cpp
  cli/simulate/interpolate.cpp
  cli/simulate/platform.cpp
  cli/simulate/rates.cpp
  cli/simulate/run_options.cpp
  cli/simulate/samples.cpp
  cli/simulate/simulate.cpp
  cli/snapshot.cpp
  cli/window_command.cpp)
gimbal_room(gimbal_cli cli)
target_link_libraries(gimbal_cli
  PUBLIC CLI11::CLI11
  PRIVATE gimbal_core gimbal_files gimbal_frame gimbal_labs gimbal_render gimbal_rotation_input gimbal_state
          gimbal_text gimbal_window nlohmann_json::nlohmann_json)
add_executable(gimbal-lab main.cpp)
target_link_libraries(gimbal-lab PRIVATE gimbal_cli gimbal_text)
target_compile_definitions(gimbal-lab PRIVATE GIMBAL_LAB_VERSION="${PROJECT_VERSION}")
# The executable lands at build/gimbal-lab, where the Makefile and README say it is.
set_target_properties(gimbal-lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
