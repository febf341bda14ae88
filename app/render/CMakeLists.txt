# The GL side of the app: the scene renderer, the framebuffer, the ImGui overlay and the
# context backends (app/platform). One library, so the window, headless and browser paths
# share it.

# GLSL sources from shaders/, embedded as raw string literals so the executable runs from
# any directory. They have no #version line: render/gl.hpp prepends GLSL 3.30 core or ES 3.00.
set(SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(SHADER_FILES
  ${SHADER_DIR}/background.vert ${SHADER_DIR}/background.frag
  ${SHADER_DIR}/mesh.vert ${SHADER_DIR}/mesh.frag
  ${SHADER_DIR}/line.vert ${SHADER_DIR}/line.frag)
set(SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
embed_files(${SHADER_OUT}/shaders gimbal::render::shaders ${SHADER_FILES})

add_library(gimbal_render STATIC
  camera.cpp
  framebuffer.cpp
  gl_program.cpp
  renderer.cpp
  overlay.cpp
  label_layout.cpp
  gif.cpp
  ${SHADER_OUT}/shaders.cpp)
gimbal_room(gimbal_render render backends)
target_include_directories(gimbal_render PRIVATE ${SHADER_OUT})
target_link_libraries(gimbal_render PUBLIC gimbal_scene Eigen3::Eigen gimbal_imgui
  PRIVATE GIF::GIF PkgConfig::IMAGEQUANT)

if(EMSCRIPTEN)
  # The browser's one backend: Emscripten's GLFW on a WebGL2 canvas. ImGui's own backends
  # come with gimbal_imgui.
  target_sources(gimbal_render PRIVATE ${PROJECT_SOURCE_DIR}/app/backends/web_context.cpp)
  return()
endif()

# glad from Debian's python3-glad, generated into the build dir. --reproducible keeps it
# offline (docs/platform.md, OpenGL loading).
set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --extensions=
          --out-path ${GLAD_DIR} c
  COMMENT "Generating the glad GL 3.3 core loader"
  VERBATIM)
add_library(gimbal_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(gimbal_glad PUBLIC ${GLAD_DIR}/include)
set_target_properties(gimbal_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The desktop backends (OSMesa, EGL, GLFW), PNG files and the headless renderer.
target_sources(gimbal_render PRIVATE
  ${PROJECT_SOURCE_DIR}/app/backends/gl_context.cpp
  ${PROJECT_SOURCE_DIR}/app/backends/osmesa_context.cpp
  ${PROJECT_SOURCE_DIR}/app/backends/egl_context.cpp
  ${PROJECT_SOURCE_DIR}/app/backends/glfw_context.cpp
  imgui_impl_opengl3_glad.cpp
  image.cpp
  headless_renderer.cpp)
target_include_directories(gimbal_render PRIVATE ${OSMESA_INCLUDE_DIRS} ${EGL_INCLUDE_DIRS})
# Each backend includes its system's GL headers, which must not come before glad's in another
# file of a unity batch; ImGui's backend is compiled with macros of its own.
set_source_files_properties(
  ${PROJECT_SOURCE_DIR}/app/backends/osmesa_context.cpp
  ${PROJECT_SOURCE_DIR}/app/backends/egl_context.cpp
  ${PROJECT_SOURCE_DIR}/app/backends/glfw_context.cpp
  imgui_impl_opengl3_glad.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The backend source includes "imgui_impl_opengl3.h" from its own folder's headers.
set_source_files_properties(imgui_impl_opengl3_glad.cpp PROPERTIES
  INCLUDE_DIRECTORIES /usr/include/imgui/backends)
target_link_libraries(gimbal_render
  PRIVATE gimbal_glad gimbal_files glfw PNG::PNG ${CMAKE_DL_LIBS})
