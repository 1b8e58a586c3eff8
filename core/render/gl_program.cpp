#include "core/render/gl_program.hpp"

#include "core/base/error.hpp"

namespace e2e::render {

namespace {

GLuint compile(const std::string& name, GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    fail(ErrorCode::kRender, name + (stage == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                                 " shader does not compile: " + log.c_str());
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const std::string& vertex_source,
                     const std::string& fragment_source,
                     const std::vector<std::pair<std::string, GLuint>>& blocks,
                     const std::vector<std::pair<std::string, GLint>>& samplers) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  GLuint fs = 0;
  try {
    fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = GlProgramName(glCreateProgram());
  const GLuint p = program_.get();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDetachShader(p, vs);
  glDetachShader(p, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(p, length, nullptr, log.data());
    fail(ErrorCode::kRender, name + " program does not link: " + log.c_str());
  }
  for (const auto& [block, binding] : blocks) {
    const GLuint index = glGetUniformBlockIndex(p, block.c_str());
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(p, index, binding);
  }
  glUseProgram(p);
  for (const auto& [sampler, unit] : samplers) {
    const GLint location = glGetUniformLocation(p, sampler.c_str());
    if (location >= 0) glUniform1i(location, unit);
  }
  glUseProgram(0);
}

GLint GlProgram::uniform(const char* name) const {
  return glGetUniformLocation(program_.get(), name);
}

}  // namespace e2e::render
