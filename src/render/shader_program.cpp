#include "render/shader_program.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

namespace sky {

std::string loadShaderSource(const std::string& name, const std::string& dir, std::string& error) {
  if (!dir.empty()) {
    const std::string path = dir + "/" + name;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      error = "cannot read shader file '" + path + "'";
      return {};
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  for (const EmbeddedShader* s = kEmbeddedShaders; s->name; ++s) {
    if (name == s->name) return s->source;
  }
  error = "no built-in shader named '" + name + "'";
  return {};
}

namespace {

GLuint compile(GLenum stage, const std::string& name, const std::string& chunkName, const std::string& chunk,
               const std::string& body, std::string& error) {
  const GLuint shader = glCreateShader(stage);
  const char* parts[] = {SKY_GLSL_PREAMBLE, "#line 1 1\n", chunk.c_str(), "\n#line 1 0\n", body.c_str()};
  glShaderSource(shader, 5, parts, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteShader(shader);
  error = "shader " + name + " failed to compile" + (chunkName.empty() ? "" : " (source 1 is " + chunkName + ")") +
          ":\n" + std::string(log.data());
  return 0;
}

}  // namespace

ShaderProgram::~ShaderProgram() { release(); }

void ShaderProgram::release() {
  if (id_) glDeleteProgram(id_);
  id_ = 0;
  uniforms_.clear();
}

ShaderProgram::ShaderProgram(ShaderProgram&& o) noexcept
    : id_(std::exchange(o.id_, 0)), uniforms_(std::move(o.uniforms_)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = std::exchange(o.id_, 0);
    uniforms_ = std::move(o.uniforms_);
  }
  return *this;
}

bool ShaderProgram::build(const std::string& vertexName, const std::string& fragmentName,
                          const std::string& fragmentChunk, const std::string& dir, std::string& error) {
  const std::string vs = loadShaderSource(vertexName, dir, error);
  if (!error.empty()) return false;
  const std::string fs = loadShaderSource(fragmentName, dir, error);
  if (!error.empty()) return false;
  const std::string chunk = fragmentChunk.empty() ? std::string() : loadShaderSource(fragmentChunk, dir, error);
  if (!error.empty()) return false;
  const GLuint v = compile(GL_VERTEX_SHADER, vertexName, "", "", vs, error);
  if (!v) return false;
  const GLuint f = compile(GL_FRAGMENT_SHADER, fragmentName, fragmentChunk, chunk, fs, error);
  if (!f) {
    glDeleteShader(v);
    return false;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, v);
  glAttachShader(program, f);
  glLinkProgram(program);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[4096] = {0};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    error = "shaders " + vertexName + " + " + fragmentName + " failed to link:\n" + log;
    return false;
  }
  if (id_) glDeleteProgram(id_);
  id_ = program;
  uniforms_.clear();
  return true;
}

GLint ShaderProgram::uniform(const char* name) const {
  const auto it = uniforms_.find(name);
  if (it != uniforms_.end()) return it->second;
  const GLint loc = glGetUniformLocation(id_, name);
  uniforms_.emplace(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, const glm::mat4& m) const {
  glUniformMatrix4fv(uniform(name), 1, GL_FALSE, glm::value_ptr(m));
}

void ShaderProgram::set(const char* name, const glm::mat3& m) const {
  glUniformMatrix3fv(uniform(name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace sky
