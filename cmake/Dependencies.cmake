# Every dependency, found once, from Debian's packages (docs/platform.md, CMake).
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(CLI11 2 REQUIRED CONFIG)
find_package(tomlplusplus 3 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PNG REQUIRED)
# Animated GIFs: giflib writes them, libimagequant (pngquant's library) finds their palette.
find_package(GIF 5 REQUIRED)

# Dear ImGui 1.86: headers and libimgui.a, which bundles the GLFW backend and needs stb, so
# wherever it lands on a link line glfw and stb must follow it; imgui.pc does not say so.
# The one ImGui target, gimbal_imgui, is the archive itself with those dependencies, so
# CMake orders them after it.
pkg_check_modules(IMAGEQUANT REQUIRED IMPORTED_TARGET imagequant)
pkg_check_modules(IMGUI REQUIRED imgui)
find_library(IMGUI_ARCHIVE NAMES libimgui.a imgui HINTS ${IMGUI_LIBRARY_DIRS} REQUIRED)
find_library(STB_LIBRARY stb HINTS ${IMGUI_LIBRARY_DIRS} REQUIRED)
add_library(gimbal_imgui STATIC IMPORTED)
set_target_properties(gimbal_imgui PROPERTIES
  IMPORTED_LOCATION ${IMGUI_ARCHIVE}
  INTERFACE_INCLUDE_DIRECTORIES "${IMGUI_INCLUDE_DIRS}"
  INTERFACE_LINK_LIBRARIES "glfw;${STB_LIBRARY}")

# Only the headers: OSMesa and EGL are opened with dlopen, never linked (docs/platform.md,
# OpenGL loading).
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(EGL REQUIRED egl)

# glad from Debian's python3-glad generates the GL loader at build time.
find_program(GLAD_EXECUTABLE glad REQUIRED)

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  find_program(XVFB_RUN xvfb-run REQUIRED)
endif()
if(BUILD_TESTING AND GIMBAL_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
