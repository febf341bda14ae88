# libFuzzer targets (clang only: configure with CC=clang CXX=clang++ -DGIMBAL_SANITIZE=ON, as
# `make fuzz` does). The project's libraries are built with the same instrumentation by the
# top-level CMakeLists. Each target checks its invariants and aborts when one fails.
function(gimbal_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND GIMBAL_FUZZERS fuzz_${name})
  set(GIMBAL_FUZZERS ${GIMBAL_FUZZERS} PARENT_SCOPE)
endfunction()

# The convert command line, through the same CLI11 set-up as gimbal-lab's main.
gimbal_fuzzer(convert LIBS gimbal_cli gimbal_text)
# The simulate and snapshot command lines, checked and not run (CommandMode::kCheckOnly).
gimbal_fuzzer(commands LIBS gimbal_cli gimbal_text)
# The state file parser, and what it accepts saves and loads back.
gimbal_fuzzer(state LIBS gimbal_labs)
# Every lab's scene and panels for every state the parser accepts: only finite numbers.
gimbal_fuzzer(labs LIBS gimbal_labs)
target_include_directories(fuzz_labs PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# The lesson-file reader and checker, and the steps it lets through.
gimbal_fuzzer(lessons LIBS gimbal_labs)
# The layout file parser.
gimbal_fuzzer(layout LIBS gimbal_window gimbal_labs)
# The core conversions with their invariants.
gimbal_fuzzer(core LIBS gimbal_core)

add_custom_target(fuzzers DEPENDS ${GIMBAL_FUZZERS})
