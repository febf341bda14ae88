// The GL API the renderer is written against: OpenGL 3.3 core through glad on the desktop,
// OpenGL ES 3.0 (WebGL2) in the browser. The renderer keeps to what both have: no geometry
// shaders, no copies between multisampled framebuffers in ES (Framebuffer::saveSamples).
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <glad/gl.h>
#endif

namespace gimbal::render {

// The GLSL version (ImGui's backend takes it), and the prologue prepended to every shader
// in shaders/, which is written once for both languages.
#ifdef __EMSCRIPTEN__
inline constexpr const char* kGlslVersion = "#version 300 es";
inline constexpr const char* kGlslPrologue =
    "#version 300 es\nprecision highp float;\nprecision highp int;\n";
#else
inline constexpr const char* kGlslVersion = "#version 330 core";
inline constexpr const char* kGlslPrologue = "#version 330 core\n";
#endif

}  // namespace gimbal::render
