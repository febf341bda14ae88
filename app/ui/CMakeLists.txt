# The ImGui panels: plain ImGui calls against the headers; the overlay runs them.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# Debian's libimgui.a bundles the GLFW backend, so wherever it lands on a link line, glfw
# must follow it; imgui.pc does not say so.
set_property(TARGET PkgConfig::IMGUI APPEND PROPERTY INTERFACE_LINK_LIBRARIES glfw)
add_library(gimbal_ui STATIC panels.cpp lessons.cpp help.cpp theme.cpp aim_exercise.cpp)
target_include_directories(gimbal_ui PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(gimbal_ui PUBLIC gimbal_core gimbal_state Eigen3::Eigen PkgConfig::IMGUI)
