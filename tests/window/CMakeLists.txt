# The interactive window. The X tests start their own X server: ctest runs them through
# xvfb-run, one server per run. -noreset keeps the server's state (the pointer position)
# when its last client, such as an xdotool command, disconnects. The rest need no display.
find_package(X11 REQUIRED)  # to read back what the server shows of the window
# The window as a process, and the screen grabs: what both executables below share.
add_library(window_test_process STATIC app_process.cpp screen_grab.cpp)
target_link_libraries(window_test_process PUBLIC gimbal_test_support gimbal_labs gimbal_render
                                                 gimbal_files X11::X11 GTest::gtest)
target_compile_definitions(window_test_process PUBLIC GIMBAL_LAB_EXE="$<TARGET_FILE:gimbal-lab>")

add_executable(window_no_display_tests window_no_display_test.cpp)
gimbal_test_program(window_no_display_tests)
target_link_libraries(window_no_display_tests PRIVATE window_test_process GTest::gtest_main)
add_dependencies(window_no_display_tests gimbal-lab)
add_test(NAME window.no_display COMMAND $<TARGET_FILE:window_no_display_tests>)
set_tests_properties(window.no_display PROPERTIES LABELS cpu)

# The X tests do not run sanitized (the Makefile's sanitize target says why), so that build
# does not compile them.
if(NOT GIMBAL_SANITIZE)
  add_executable(window_tests window_input_test.cpp window_files_test.cpp)
  gimbal_test_program(window_tests)
  target_link_libraries(window_tests PRIVATE window_test_process GTest::gtest_main)
  add_dependencies(window_tests gimbal-lab)
  # Two X servers of their own, so that the two halves run side by side: each on a display
  # number of its own (xvfb-run -a, left to choose, can give two servers started at once the
  # same one).
  add_test(NAME window.x11.input
           COMMAND ${XVFB_RUN} -n 97 -s "-screen 0 1920x1080x24 -noreset"
                   $<TARGET_FILE:window_tests> --gtest_filter=WindowX11Input.*)
  add_test(NAME window.x11.files
           COMMAND ${XVFB_RUN} -n 98 -s "-screen 0 1920x1080x24 -noreset"
                   $<TARGET_FILE:window_tests> --gtest_filter=WindowX11Files.*)
  set_tests_properties(window.x11.input window.x11.files PROPERTIES TIMEOUT 300 LABELS x11 COST 60)
endif()

gimbal_gtest(window_unit_tests cpu SOURCES window_units_test.cpp LIBS gimbal_window)
target_compile_definitions(window_unit_tests PRIVATE README_PATH="${PROJECT_SOURCE_DIR}/README.md")
