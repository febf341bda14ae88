cmake_minimum_required(VERSION 3.25)
# C is needed for the glad loader that is generated at build time.
project(gimbal_lab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>
                    $<$<COMPILE_LANGUAGE:CXX>:-Wpedantic>)

if(EMSCRIPTEN)
  include(cmake/Web.cmake)
  add_subdirectory(core)
  add_subdirectory(app)
  return()
endif()

# BUILD_TESTING (on by default) builds the tests and benchmarks.
include(CTest)
# GIMBAL_FUZZ builds the libFuzzer targets of tests/fuzz with clang, and every library they
# use with the same instrumentation (`make fuzz` configures build-fuzz/ so).
option(GIMBAL_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(GIMBAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GIMBAL_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
include(cmake/Dependencies.cmake)

add_subdirectory(core)
add_subdirectory(app)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(GIMBAL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
