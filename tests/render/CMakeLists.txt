# A second process for the tests that need the other headless backend.
add_executable(render_peer render_peer.cpp)
target_link_libraries(render_peer PRIVATE gimbal_render)

gimbal_gtest(render_test gl SOURCES render_test.cpp backends_test.cpp png_test.cpp
  LIBS gimbal_render)
target_compile_definitions(render_test PRIVATE RENDER_PEER="$<TARGET_FILE:render_peer>")
add_dependencies(render_test render_peer)

# Every registered lab rendered headlessly, panels and all, and a lab from the test directory.
gimbal_gtest(labs_render_test gl SOURCES labs_render_test.cpp
  LIBS gimbal_frame gimbal_render gimbal_labs gimbal_throwaway_lab)
target_compile_definitions(labs_render_test PRIVATE
  OTHER_LANGUAGES_LESSONS="${PROJECT_SOURCE_DIR}/tests/labs/lessons/other-languages.toml")

# Every preset and lesson step at the classrooms' sizes and font scales: no row cut.
gimbal_gtest(layout_test gl SOURCES layout_test.cpp LIBS gimbal_frame gimbal_render gimbal_labs)

# Every preset's scene labels, drawn over the rendered scene: 4.5:1 or better.
gimbal_gtest(label_contrast_test gl SOURCES label_contrast_test.cpp
  LIBS gimbal_render gimbal_labs)

# Not a test: costs of a 1280×720 frame and of PNG encoding, run by hand.
if(GIMBAL_BENCHMARKS)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE gimbal_render benchmark::benchmark)
endif()

# The window backend needs an X server: ctest runs it under xvfb-run. The sanitized build
# (make sanitize) runs no x11 test, so it does not build this one.
if(NOT GIMBAL_SANITIZE)
  add_executable(render_window_test window_test.cpp)
  target_link_libraries(render_window_test PRIVATE gimbal_render GTest::gtest_main)
  target_compile_definitions(render_window_test PRIVATE RENDER_PEER="$<TARGET_FILE:render_peer>")
  add_dependencies(render_window_test render_peer)
  add_test(NAME render_window_test
           COMMAND ${XVFB_RUN} -n 96 -s "-screen 0 1280x720x24" $<TARGET_FILE:render_window_test>)
  set_tests_properties(render_window_test PROPERTIES LABELS x11)
endif()
