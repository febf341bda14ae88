#include "backends/gl_context.hpp"

#include <glad/gl.h>

#include "backends/backends.hpp"

namespace gimbal::backends {

namespace {

unsigned long nextContextId = 1;
unsigned long gladLoadedFor = 0;  // id of the context glad's pointers belong to, 0 = none
const GlContext* procSource = nullptr;

// Measured here: once an EGL context has been released, an OSMesa context of the same
// process draws nothing, or crashes. Both drive Mesa's shared libglapi, EGL through glvnd's
// dispatch, and they do not agree on what is current. So a process commits to the first
// headless library it makes a context with. Auto = none yet.
Backend committedHeadless = Backend::Auto;

// glad's loader callback has no user pointer, so the context being loaded is kept here.
GLADapiproc loadProc(const char* name) { return procSource->getProcAddress(name); }

}  // namespace

bool parseBackend(std::string_view text, Backend& backend) {
  if (text == "auto") {
    backend = Backend::Auto;
  } else if (text == "osmesa") {
    backend = Backend::OSMesa;
  } else if (text == "egl") {
    backend = Backend::EGL;
  } else {
    return false;
  }
  return true;
}

const char* backendName(Backend backend) {
  switch (backend) {
    case Backend::Auto:
      return "auto";
    case Backend::OSMesa:
      return "OSMesa";
    case Backend::EGL:
      return "EGL";
  }
  return "?";
}

GlContext::GlContext() : id_(nextContextId++) {}

bool GlContext::activate(std::string& error) {
  if (!makeCurrent()) {
    error = std::string(name()) + ": could not make the context current";
    return false;
  }
  if (gladLoadedFor == id_) return true;
  procSource = this;
  const int version = gladLoadGL(loadProc);
  procSource = nullptr;
  if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    gladLoadedFor = 0;
    error = std::string(name()) + ": glad could not load OpenGL 3.3 core functions";
    return false;
  }
  gladLoadedFor = id_;
  return true;
}

std::unique_ptr<GlContext> createHeadless(Backend backend, std::string& error,
                                          const HeadlessLibraries& libraries) {
  std::string reasons;
  auto attempt = [&](Backend which) -> std::unique_ptr<GlContext> {
    std::string why;
    std::unique_ptr<GlContext> context;
    if (committedHeadless != Backend::Auto && committedHeadless != which) {
      why = std::string("this process already uses ") + backendName(committedHeadless) +
            ", and the two cannot share a process (Mesa's libglapi)";
    } else {
      context = which == Backend::OSMesa ? createOsMesaContext(libraries.osmesa, why)
                                         : createEglContext(libraries.egl, why);
      if (context && !context->activate(why)) context.reset();
      if (context) committedHeadless = which;
    }
    if (!context)
      reasons += std::string(reasons.empty() ? "" : "; ") + backendName(which) + ": " + why;
    return context;
  };
  std::unique_ptr<GlContext> context;
  if (backend == Backend::Auto) {
    context = attempt(Backend::OSMesa);
    if (!context) context = attempt(Backend::EGL);
  } else {
    context = attempt(backend);
  }
  if (!context) error = "no headless OpenGL 3.3 backend works (tried " + reasons + ")";
  return context;
}

}  // namespace gimbal::backends
