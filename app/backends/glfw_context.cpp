// The GLFW window backend. GLFW opens libGL itself, so nothing here links libGL.
#include <GLFW/glfw3.h>

#include "backends/gl_context.hpp"

namespace gimbal::backends {

namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

class GlfwContext final : public WindowContext {
 public:
  explicit GlfwContext(GLFWwindow* window) : window_(window) {}
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  const char* name() const override { return "GLFW"; }
  Proc getProcAddress(const char* name) const override { return glfwGetProcAddress(name); }
  void swapBuffers() override { glfwSwapBuffers(window_); }
  void pollEvents() override { glfwPollEvents(); }
  bool shouldClose() const override { return glfwWindowShouldClose(window_); }
  void framebufferSize(int& width, int& height) const override {
    glfwGetFramebufferSize(window_, &width, &height);
  }
  float contentScale() const override {
    float x = 1.0f, unusedY = 1.0f;
    glfwGetWindowContentScale(window_, &x, &unusedY);
    return x;
  }
  GLFWwindow* handle() const override { return window_; }

 protected:
  bool makeCurrent() override {
    glfwMakeContextCurrent(window_);
    return glfwGetCurrentContext() == window_;
  }

 private:
  GLFWwindow* window_;
};

}  // namespace

std::unique_ptr<WindowContext> createWindow(int width, int height, const std::string& title,
                                            std::string& error) {
  if (!glfwInit()) {
    error = "GLFW: " + lastGlfwError();
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    error = "GLFW: " + lastGlfwError();
    glfwTerminate();
    return nullptr;
  }
  auto context = std::make_unique<GlfwContext>(window);
  if (!context->activate(error)) return nullptr;
  return context;
}

}  // namespace gimbal::backends
