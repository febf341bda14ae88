// OpenGL 3.3 core contexts behind one small interface, chosen at run time: OSMesa and EGL
// surfaceless for headless rendering, a GLFW window for the interactive app. OSMesa and EGL
// are opened with dlopen and GLFW opens libGL itself, so one executable serves all three
// without linking libGL and libOSMesa side by side (docs/platform.md, OpenGL loading).
#pragma once

#include <memory>
#include <string>
#include <string_view>

struct GLFWwindow;

namespace gimbal::backends {

enum class Backend { Auto, OSMesa, EGL };

// "auto", "osmesa", "egl" ↔ Backend. parseBackend returns false for any other text.
bool parseBackend(std::string_view text, Backend& backend);
const char* backendName(Backend backend);

// Shared libraries the headless backends open. Tests point them at missing files to check
// the error text; everything else uses the defaults.
struct HeadlessLibraries {
  std::string osmesa = "libOSMesa.so.8";
  std::string egl = "libEGL.so.1";
};

class GlContext {
 public:
  using Proc = void (*)();
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread and points glad at its functions
  // (glad's pointers are global, so switching contexts reloads them). Call before any GL.
  bool activate(std::string& error);

  virtual const char* name() const = 0;  // "OSMesa", "EGL", "GLFW"
  virtual Proc getProcAddress(const char* name) const = 0;

 protected:
  GlContext();
  virtual bool makeCurrent() = 0;

 private:
  unsigned long id_;  // unique per context, so glad is reloaded when the context changes
};

// A window with a GL 3.3 core, forward-compatible context (GLFW). Its framebuffer 0 is the
// screen; draw into a render::Framebuffer and blit it there, then swapBuffers.
class WindowContext : public GlContext {
 public:
  virtual void swapBuffers() = 0;
  virtual void pollEvents() = 0;
  virtual bool shouldClose() const = 0;
  virtual void framebufferSize(int& width, int& height) const = 0;
  // How many framebuffer pixels a "96 dpi pixel" is: the monitor's content scale, or the
  // browser's device pixel ratio. Text is rasterised at this scale.
  virtual float contentScale() const = 0;
  virtual GLFWwindow* handle() const = 0;  // for ImGui_ImplGlfw and input callbacks
};

// A headless context. Auto tries OSMesa, then EGL. On failure returns null and `error`
// names every backend tried and why it failed. The new context is already activated.
// A process uses one headless library: after the first context, asking for the other one
// fails (OSMesa and EGL share Mesa's libglapi and break each other; see gl_context.cpp).
std::unique_ptr<GlContext> createHeadless(Backend backend, std::string& error,
                                          const HeadlessLibraries& libraries = {});

// A visible width×height window titled `title`, activated. Null with `error` on failure
// (e.g. no display).
std::unique_ptr<WindowContext> createWindow(int width, int height, const std::string& title,
                                            std::string& error);

}  // namespace gimbal::backends
