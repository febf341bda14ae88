// The headless backends' constructors, used by createHeadless (gl_context.cpp).
#pragma once

#include <memory>
#include <string>

#include "backends/gl_context.hpp"

namespace gimbal::backends {

// Each returns null and sets `error` to one line saying why when the backend fails.
std::unique_ptr<GlContext> createOsMesaContext(const std::string& library, std::string& error);
std::unique_ptr<GlContext> createEglContext(const std::string& library, std::string& error);

}  // namespace gimbal::backends
