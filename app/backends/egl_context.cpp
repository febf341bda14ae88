// EGL surfaceless: the headless backend that remains after Mesa 25.1 removed OSMesa. It has
// no default framebuffer (EGL_NO_SURFACE); everything draws into our own FBO.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <type_traits>

#include "backends/backends.hpp"

namespace gimbal::backends {

namespace {

struct EglApi {
  PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
  PFNEGLQUERYSTRINGPROC queryString = nullptr;
  PFNEGLGETPLATFORMDISPLAYPROC getPlatformDisplay = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLBINDAPIPROC bindApi = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC createContext = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
  PFNEGLGETERRORPROC getError = nullptr;
};

class EglContext final : public GlContext {
 public:
  EglContext(const EglApi& api, EGLDisplay display, EGLContext context)
      : api_(api), display_(display), context_(context) {}
  // The display is shared by every EGL context of the process, so it is not terminated.
  ~EglContext() override {
    api_.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    api_.destroyContext(display_, context_);
  }

  const char* name() const override { return "EGL"; }
  Proc getProcAddress(const char* name) const override { return api_.getProcAddress(name); }

 protected:
  bool makeCurrent() override {
    return api_.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
  }

 private:
  EglApi api_;
  EGLDisplay display_;
  EGLContext context_;
};

std::string eglErrorText(const EglApi& api) {
  char text[32];
  std::snprintf(text, sizeof text, "EGL error 0x%04X", api.getError());
  return text;
}

}  // namespace

std::unique_ptr<GlContext> createEglContext(const std::string& library, std::string& error) {
  // Never closed, as with OSMesa: the Mesa driver it loads does not support unloading.
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    error = dlerror();
    return nullptr;
  }
  EglApi api;
  api.getProcAddress =
      reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(handle, "eglGetProcAddress"));
  if (!api.getProcAddress) {
    error = library + " has no eglGetProcAddress";
    return nullptr;
  }
  auto load = [&](auto& function, const char* name) {
    function =
        reinterpret_cast<std::remove_reference_t<decltype(function)>>(api.getProcAddress(name));
    return function != nullptr;
  };
  if (!load(api.queryString, "eglQueryString") ||
      !load(api.getPlatformDisplay, "eglGetPlatformDisplay") ||
      !load(api.initialize, "eglInitialize") || !load(api.bindApi, "eglBindAPI") ||
      !load(api.chooseConfig, "eglChooseConfig") || !load(api.createContext, "eglCreateContext") ||
      !load(api.makeCurrent, "eglMakeCurrent") || !load(api.destroyContext, "eglDestroyContext") ||
      !load(api.getError, "eglGetError")) {
    error = library + " lacks EGL 1.5 entry points";
    return nullptr;
  }
  const char* clientExtensions = api.queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!clientExtensions || !std::strstr(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    error = "EGL_MESA_platform_surfaceless is not supported";
    return nullptr;
  }
  EGLDisplay display =
      api.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !api.initialize(display, &major, &minor)) {
    error = "no surfaceless EGL display (" + eglErrorText(api) + ")";
    return nullptr;
  }
  if (!api.bindApi(EGL_OPENGL_API)) {
    error = "eglBindAPI(EGL_OPENGL_API) failed (" + eglErrorText(api) + ")";
    return nullptr;
  }
  // Pbuffer-capable configs are the ones the surfaceless platform offers; the default
  // (window) surface type would match none.
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  if (!api.chooseConfig(display, configAttributes, &config, 1, &configCount) || configCount < 1) {
    error = "no EGL config for desktop OpenGL (" + eglErrorText(api) + ")";
    return nullptr;
  }
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
  EGLContext context = api.createContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT) {
    error = "eglCreateContext gave no OpenGL 3.3 core context (" + eglErrorText(api) + ")";
    return nullptr;
  }
  return std::make_unique<EglContext>(api, display, context);
}

}  // namespace gimbal::backends
