# A second process for the tests that need the other headless backend.
add_executable(render_peer render_peer.cpp)
target_link_libraries(render_peer PRIVATE gimbal_render)

add_executable(render_test render_test.cpp)
target_link_libraries(render_test PRIVATE gimbal_render GTest::gtest_main)
target_compile_definitions(render_test PRIVATE RENDER_PEER="$<TARGET_FILE:render_peer>")
add_dependencies(render_test render_peer)
gtest_discover_tests(render_test)

# Not a test: costs of a 1280×720 frame and of PNG encoding, run by hand.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE gimbal_render benchmark::benchmark)

# The window backend needs an X server: ctest runs it under xvfb-run.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_executable(render_window_test window_test.cpp)
  target_link_libraries(render_window_test PRIVATE gimbal_render GTest::gtest_main)
  target_compile_definitions(render_window_test PRIVATE RENDER_PEER="$<TARGET_FILE:render_peer>")
  add_dependencies(render_window_test render_peer)
  add_test(NAME render_window_test
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:render_window_test>)
endif()
