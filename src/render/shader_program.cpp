#include "render/shader_program.h"

#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "core/io/file_read.h"

namespace sky {

std::string loadShaderSource(const std::string& name, const std::string& dir, std::string& error) {
  if (!dir.empty()) {
    const std::string path = dir + "/" + name;
    constexpr std::size_t kMaxShaderBytes = std::size_t{1} << 20;  // the largest is 20 kB
    std::string text;
    if (!readFile(path, "shader file", kMaxShaderBytes, text, error)) return {};
    return text;
  }
  for (const EmbeddedShader* s = kEmbeddedShaders; s->name; ++s) {
    if (name == s->name) return s->source;
  }
  error = "no built-in shader named '" + name + "'";
  return {};
}

namespace {

GLuint compile(GLenum stage, const std::string& name, const std::vector<std::string>& chunkNames,
               const std::vector<std::string>& chunks, const std::string& body, std::string& error) {
  const GLuint shader = glCreateShader(stage);
  // Chunk i is source string i + 1 (its own line numbers), the file itself source string 0.
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < chunks.size(); ++i) lines.push_back("#line 1 " + std::to_string(i + 1) + "\n");
  std::vector<const char*> parts = {SKY_GLSL_PREAMBLE};
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    parts.push_back(lines[i].c_str());
    parts.push_back(chunks[i].c_str());
    parts.push_back("\n");
  }
  parts.push_back("#line 1 0\n");
  parts.push_back(body.c_str());
  glShaderSource(shader, static_cast<GLsizei>(parts.size()), parts.data(), nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteShader(shader);
  std::string sources;
  for (std::size_t i = 0; i < chunkNames.size(); ++i) {
    sources += (i ? ", source " : " (source ") + std::to_string(i + 1) + " is " + chunkNames[i];
  }
  if (!sources.empty()) sources += ")";
  error = "shader " + name + " failed to compile" + sources + ":\n" + std::string(log.data());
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
                          const std::vector<std::string>& fragmentChunks, const std::string& dir, std::string& error,
                          const std::vector<std::string>& vertexChunks) {
  const std::string vs = loadShaderSource(vertexName, dir, error);
  if (!error.empty()) return false;
  const std::string fs = loadShaderSource(fragmentName, dir, error);
  if (!error.empty()) return false;
  const auto load = [&](const std::vector<std::string>& names, std::vector<std::string>& sources) {
    for (const std::string& name : names) {
      sources.push_back(loadShaderSource(name, dir, error));
      if (!error.empty()) return false;
    }
    return true;
  };
  std::vector<std::string> vertexSources, fragmentSources;
  if (!load(vertexChunks, vertexSources) || !load(fragmentChunks, fragmentSources)) return false;
  const GLuint v = compile(GL_VERTEX_SHADER, vertexName, vertexChunks, vertexSources, vs, error);
  if (!v) return false;
  const GLuint f = compile(GL_FRAGMENT_SHADER, fragmentName, fragmentChunks, fragmentSources, fs, error);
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
