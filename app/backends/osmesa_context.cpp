// OSMesa: Mesa's off-screen software context, the default headless backend on Debian 12.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdint>
#include <vector>

#include "backends/backends.hpp"

namespace gimbal::backends {

namespace {

using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using GetProcAddress = OSMESAproc (*)(const char*);
using DestroyContext = void (*)(OSMesaContext);

// OSMesaMakeCurrent needs a colour buffer; we draw into our own FBO, so a tiny one does.
constexpr int kBufferSize = 16;

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(OSMesaContext context, MakeCurrent makeCurrent, GetProcAddress getProc,
                DestroyContext destroy)
      : context_(context),
        makeCurrent_(makeCurrent),
        getProc_(getProc),
        destroy_(destroy),
        buffer_(kBufferSize * kBufferSize * 4) {}
  ~OsMesaContext() override { destroy_(context_); }

  const char* name() const override { return "OSMesa"; }
  Proc getProcAddress(const char* name) const override { return getProc_(name); }

 protected:
  bool makeCurrent() override {
    return makeCurrent_(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize);
  }

 private:
  OSMesaContext context_;
  MakeCurrent makeCurrent_;
  GetProcAddress getProc_;
  DestroyContext destroy_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext(const std::string& library, std::string& error) {
  // RTLD_LOCAL keeps libOSMesa's own gl* symbols out of the global namespace. The library is
  // never closed: Mesa does not support being unloaded and reloaded within a process.
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    error = dlerror();
    return nullptr;
  }
  auto create = reinterpret_cast<CreateContextAttribs>(dlsym(handle, "OSMesaCreateContextAttribs"));
  auto makeCurrent = reinterpret_cast<MakeCurrent>(dlsym(handle, "OSMesaMakeCurrent"));
  auto getProc = reinterpret_cast<GetProcAddress>(dlsym(handle, "OSMesaGetProcAddress"));
  auto destroy = reinterpret_cast<DestroyContext>(dlsym(handle, "OSMesaDestroyContext"));
  if (!create || !makeCurrent || !getProc || !destroy) {
    error = library + " lacks the OSMesa 3.3 core entry points (OSMesaCreateContextAttribs)";
    return nullptr;
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = create(attributes, nullptr);
  if (!context) {
    error = "OSMesaCreateContextAttribs returned no OpenGL 3.3 core context";
    return nullptr;
  }
  return std::make_unique<OsMesaContext>(context, makeCurrent, getProc, destroy);
}

}  // namespace gimbal::backends
