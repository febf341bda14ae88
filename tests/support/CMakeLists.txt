# Helpers shared by the tests that run the gimbal-lab executable and look at its images.
add_library(gimbal_test_support STATIC run_command.cpp image_compare.cpp gif_decode.cpp)
target_include_directories(gimbal_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gimbal_test_support PUBLIC PkgConfig::STB PRIVATE GIF::GIF)
