// A linked GLSL program (internal to the renderer). Needs a current GL context.
#pragma once

#include <string>

namespace gimbal::render {

class GlProgram {
 public:
  GlProgram() = default;
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  // Compiles (each source after kGlslPrologue) and links. On failure returns false with
  // the stage name, `label` and the driver's log in `error`.
  bool build(const char* label, const char* vertex, const char* fragment, std::string& error);
  unsigned id() const { return id_; }
  int uniform(const char* name) const;

 private:
  unsigned id_ = 0;
};

}  // namespace gimbal::render
