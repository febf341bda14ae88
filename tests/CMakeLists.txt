# Tests, labelled by what they need, so that `ctest -L cpu` runs without GL or a display:
#   cpu  plain code and the CLI without rendering;
#   gl   a headless GL context (OSMesa or EGL, llvmpipe);
#   x11  an X server (each such test starts Xvfb through xvfb-run);
#   web  the browser's page (make web) in headless Chromium;
#   install  `cmake --install` and the .deb, run and validated (not in the sanitized build,
#            which installs nothing: they test the packaging, not the program's memory).
include(GoogleTest)

# gimbal_test_program(<target>): a test program's own code is compiled at -O1 in a release
# build (the code it tests keeps the build's -O3 in the libraries it links), which takes a
# fifth less time than -O3 for these Eigen- and GoogleTest-heavy files. The benchmarks keep
# the build's flags.
function(gimbal_test_program target)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O1)
  endif()
endfunction()

# gimbal_gtest(<target> <label> SOURCES ... LIBS ...): a GoogleTest executable whose tests
# ctest discovers one by one, with the label.
function(gimbal_gtest target label)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${T_SOURCES})
  gimbal_test_program(${target})
  target_link_libraries(${target} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(${target} PROPERTIES LABELS ${label})
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(state)
add_subdirectory(labs)
add_subdirectory(cli)
add_subdirectory(peers)
add_subdirectory(snapshot)
if(GIMBAL_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(render)
add_subdirectory(scene)
add_subdirectory(window)
add_subdirectory(hostile)
add_subdirectory(web)
add_subdirectory(architecture)
if(NOT GIMBAL_SANITIZE)  # no install rules there (CMakeLists.txt)
  add_subdirectory(install)
endif()
