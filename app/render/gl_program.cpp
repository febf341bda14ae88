#include "render/gl_program.hpp"

#include <vector>

#include "render/gl.hpp"

namespace gimbal::render {

namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  if (isProgram) {
    glGetProgramInfoLog(object, length, nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  return log.data();
}

GLuint compile(GLenum stage, const char* source, const char* label, std::string& error) {
  GLuint shader = glCreateShader(stage);
  const char* sources[] = {kGlslPrologue, source};
  glShaderSource(shader, 2, sources, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const char* stageName = stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
    error = std::string(label) + " " + stageName + " shader: " + infoLog(shader, false);
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

GlProgram::~GlProgram() { glDeleteProgram(id_); }

bool GlProgram::build(const char* label, const char* vertex, const char* fragment,
                      std::string& error) {
  const GLenum stages[] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
  const char* sources[] = {vertex, fragment};
  std::vector<GLuint> shaders;
  bool ok = true;
  for (int i = 0; i < 2 && ok; ++i) {
    const GLuint shader = compile(stages[i], sources[i], label, error);
    ok = shader != 0;
    if (ok) shaders.push_back(shader);
  }
  if (ok) {
    id_ = glCreateProgram();
    for (GLuint shader : shaders) glAttachShader(id_, shader);
    glLinkProgram(id_);
    GLint linked = GL_FALSE;
    glGetProgramiv(id_, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
      error = std::string(label) + " program link: " + infoLog(id_, true);
      glDeleteProgram(id_);
      id_ = 0;
      ok = false;
    }
  }
  for (GLuint shader : shaders) glDeleteShader(shader);
  return ok;
}

int GlProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

}  // namespace gimbal::render
