# The browser build (make web): the same core, labs, scenes, panels and renderer as the
# desktop window, compiled by Debian's Emscripten for WebGL2 (docs/web.md). Emscripten's
# toolchain looks only in its own sysroot, so the header-only libraries come from Debian's
# include folders by path, and Dear ImGui from its Debian source package (IMGUI_SOURCE_DIR,
# which `make web` fetches with apt-get source).
set(IMGUI_SOURCE_DIR "" CACHE PATH "Dear ImGui 1.86 sources (Debian's source package imgui)")
if(NOT EXISTS ${IMGUI_SOURCE_DIR}/imgui.cpp)
  message(FATAL_ERROR "IMGUI_SOURCE_DIR (${IMGUI_SOURCE_DIR}) has no imgui.cpp; `make web` fetches it")
endif()

# -fexceptions: the state file and the labs report bad input as exceptions.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

add_library(Eigen3::Eigen INTERFACE IMPORTED)
target_include_directories(Eigen3::Eigen SYSTEM INTERFACE /usr/include/eigen3)
# nlohmann/json.hpp sits in /usr/include, which must not be on an Emscripten include path
# (its libc headers are not Emscripten's): a folder holding only a link to it stands in.
set(WEB_INCLUDE_LINKS ${CMAKE_BINARY_DIR}/include-links)
file(MAKE_DIRECTORY ${WEB_INCLUDE_LINKS})
file(CREATE_LINK /usr/include/nlohmann ${WEB_INCLUDE_LINKS}/nlohmann SYMBOLIC)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${WEB_INCLUDE_LINKS})
# toml++ the same way, header-only here (the desktop links Debian's libtomlplusplus).
file(CREATE_LINK /usr/include/toml++ ${WEB_INCLUDE_LINKS}/toml++ SYMBOLIC)
add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
target_include_directories(tomlplusplus::tomlplusplus SYSTEM INTERFACE ${WEB_INCLUDE_LINKS})

# The GIF encoder's libraries (render/gif.cpp) from their Debian source packages, which
# `make web` fetches (app/web/fetch_encoder_sources.sh), under the names the desktop finds.
# Where `make web` fetches them: the build folder itself.
set(ENCODER_SOURCE_DIR ${CMAKE_BINARY_DIR} CACHE PATH "giflib 5.2.1 and libimagequant 2.17.0 sources")
set(GIFLIB_DIR ${ENCODER_SOURCE_DIR}/giflib-5.2.1)
set(IMAGEQUANT_DIR ${ENCODER_SOURCE_DIR}/libimagequant-2.17.0)
if(NOT EXISTS ${GIFLIB_DIR}/egif_lib.c OR NOT EXISTS ${IMAGEQUANT_DIR}/libimagequant.c)
  message(FATAL_ERROR "ENCODER_SOURCE_DIR (${ENCODER_SOURCE_DIR}) has not the encoder sources; `make web` fetches them")
endif()
add_library(gimbal_giflib STATIC ${GIFLIB_DIR}/egif_lib.c ${GIFLIB_DIR}/gif_err.c
  ${GIFLIB_DIR}/gif_hash.c ${GIFLIB_DIR}/gifalloc.c ${GIFLIB_DIR}/openbsd-reallocarray.c)
target_include_directories(gimbal_giflib SYSTEM PUBLIC ${GIFLIB_DIR})
add_library(GIF::GIF ALIAS gimbal_giflib)
add_library(gimbal_imagequant STATIC ${IMAGEQUANT_DIR}/libimagequant.c ${IMAGEQUANT_DIR}/blur.c
  ${IMAGEQUANT_DIR}/kmeans.c ${IMAGEQUANT_DIR}/mediancut.c ${IMAGEQUANT_DIR}/mempool.c
  ${IMAGEQUANT_DIR}/nearest.c ${IMAGEQUANT_DIR}/pam.c)
target_include_directories(gimbal_imagequant SYSTEM PUBLIC ${IMAGEQUANT_DIR})
add_library(PkgConfig::IMAGEQUANT ALIAS gimbal_imagequant)
# Their C files are compiled one by one, as their own builds do.
set_target_properties(gimbal_giflib gimbal_imagequant PROPERTIES UNITY_BUILD OFF)

# ImGui's core and its GLFW and OpenGL3 backends, which know Emscripten's GLFW and WebGL2.
add_library(gimbal_imgui STATIC
  ${IMGUI_SOURCE_DIR}/imgui.cpp
  ${IMGUI_SOURCE_DIR}/imgui_draw.cpp
  ${IMGUI_SOURCE_DIR}/imgui_tables.cpp
  ${IMGUI_SOURCE_DIR}/imgui_widgets.cpp
  ${IMGUI_SOURCE_DIR}/backends/imgui_impl_glfw.cpp
  ${IMGUI_SOURCE_DIR}/backends/imgui_impl_opengl3.cpp)
target_include_directories(gimbal_imgui SYSTEM PUBLIC ${IMGUI_SOURCE_DIR})
# ImGui's files are compiled one by one, as ImGui builds them: its GLFW backend's headers
# would otherwise tell the OpenGL3 backend that desktop GL's glPolygonMode exists.
set_target_properties(gimbal_imgui PROPERTIES UNITY_BUILD OFF)
