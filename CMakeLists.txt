cmake_minimum_required(VERSION 3.25)
# C is needed for the glad loader that is generated at build time.
project(gimbal_lab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Unity builds (CMake's batches of a target's sources compiled as one file) halve the build:
# most of a file's compile time goes to the headers it shares with its neighbours (Eigen,
# nlohmann::json, GoogleTest, CLI11). Names in anonymous namespaces must therefore differ
# between the files of a target. -DCMAKE_UNITY_BUILD=OFF builds file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>
                    $<$<COMPILE_LANGUAGE:CXX>:-Wpedantic>)

include(cmake/Rooms.cmake)
if(EMSCRIPTEN)
  include(cmake/Web.cmake)
  add_subdirectory(core)
  add_subdirectory(app)
  return()
endif()

# lld links in about a third of GNU ld's time, the sanitized programs most; used when it is
# there (make sanitize installs it; Debian's emscripten, which make web needs, brings it).
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld GIMBAL_HAVE_LLD)
if(GIMBAL_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

# BUILD_TESTING (on by default) builds the tests.
include(CTest)
# GIMBAL_BENCHMARKS (on by default, with BUILD_TESTING) builds the benchmarks of `make bench`.
option(GIMBAL_BENCHMARKS "Build the benchmarks (make bench)" ON)
# GIMBAL_SANITIZE builds everything with AddressSanitizer and UndefinedBehaviorSanitizer, and
# the libFuzzer targets of tests/fuzz: one clang build serves both `make sanitize` and `make
# fuzz` (build-asan/). Every object also carries libFuzzer's coverage instrumentation
# (fuzzer-no-link, whose hooks the sanitizer runtime stubs out in the test programs); only
# the fuzz mains link libFuzzer itself.
option(GIMBAL_SANITIZE "Build with ASan and UBSan, and the libFuzzer targets (clang)" OFF)
if(GIMBAL_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GIMBAL_SANITIZE needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
include(cmake/Dependencies.cmake)

add_subdirectory(core)
add_subdirectory(app)
# The sanitized build is for running tests, never for installing.
if(NOT GIMBAL_SANITIZE)
  include(cmake/Install.cmake)
endif()

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(GIMBAL_SANITIZE)
  add_subdirectory(tests/fuzz)
endif()
