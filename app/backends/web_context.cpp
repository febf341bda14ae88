// The browser backend: Emscripten's GLFW on the page's canvas, with a WebGL2 (OpenGL ES 3.0)
// context. WebGL2's functions are linked, not loaded, so activating is making current. The
// canvas fills the page (index.html's CSS); its pixel size follows the page's size times the
// device pixel ratio, so window coordinates, framebuffer pixels and screen pixels are one.
#include <emscripten/html5.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "backends/gl_context.hpp"

namespace gimbal::backends {

namespace {

unsigned long nextContextId = 1;

// The canvas's size in device pixels: the CSS size it is laid out at, times the ratio.
void pagePixels(int& width, int& height) {
  double cssWidth = 0.0, cssHeight = 0.0;
  emscripten_get_element_css_size("#canvas", &cssWidth, &cssHeight);
  const double ratio = emscripten_get_device_pixel_ratio();
  width = static_cast<int>(cssWidth * ratio + 0.5);
  height = static_cast<int>(cssHeight * ratio + 0.5);
}

class WebContext final : public WindowContext {
 public:
  explicit WebContext(GLFWwindow* window) : window_(window) {
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, this, false, &onResize);
  }
  ~WebContext() override {
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, false, nullptr);
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  const char* name() const override { return "WebGL2"; }
  Proc getProcAddress(const char* name) const override { return glfwGetProcAddress(name); }
  void swapBuffers() override {}  // the browser shows the canvas when the frame returns
  void pollEvents() override {}   // events arrive as callbacks between frames
  bool shouldClose() const override { return false; }
  void framebufferSize(int& width, int& height) const override {
    glfwGetFramebufferSize(window_, &width, &height);
  }
  float contentScale() const override {
    return static_cast<float>(emscripten_get_device_pixel_ratio());
  }
  GLFWwindow* handle() const override { return window_; }

  // Keeps the canvas's pixels matched to the page (a resize, a zoom, another screen).
  void fitCanvas() {
    int width = 0, height = 0;
    pagePixels(width, height);
    int now = 0, nowHeight = 0;
    glfwGetWindowSize(window_, &now, &nowHeight);
    if (width > 0 && height > 0 && (width != now || height != nowHeight)) {
      glfwSetWindowSize(window_, width, height);
    }
  }

 protected:
  bool makeCurrent() override {
    glfwMakeContextCurrent(window_);
    return glfwGetCurrentContext() == window_;
  }

 private:
  static EM_BOOL onResize(int, const EmscriptenUiEvent*, void* self) {
    static_cast<WebContext*>(self)->fitCanvas();
    return EM_FALSE;
  }

  GLFWwindow* window_;
};

}  // namespace

GlContext::GlContext() : id_(nextContextId++) {}

bool GlContext::activate(std::string& error) {
  if (makeCurrent()) return true;
  error = std::string(name()) + ": could not make the context current";
  return false;
}

// The size asked for is the page's: the canvas fills it.
std::unique_ptr<WindowContext> createWindow(int, int, const std::string& title,
                                            std::string& error) {
  if (!glfwInit()) {
    error = "GLFW could not start in this page";
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);  // WebGL2
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  // The app resolves its own 4x multisampled framebuffer into the canvas; a blit into a
  // multisampled canvas would be an error in ES 3.0.
  glfwWindowHint(GLFW_SAMPLES, 0);
  int width = 0, height = 0;
  pagePixels(width, height);
  GLFWwindow* window = glfwCreateWindow(width > 0 ? width : 1280, height > 0 ? height : 720,
                                        title.c_str(), nullptr, nullptr);
  if (!window) {
    error = "this browser has no WebGL2";
    glfwTerminate();
    return nullptr;
  }
  auto context = std::make_unique<WebContext>(window);
  if (!context->activate(error)) return nullptr;
  return context;
}

}  // namespace gimbal::backends
