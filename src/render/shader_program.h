// A linked GLSL program built from files in shaders/. The #version line and precision
// qualifiers are prepended per target, then any shared chunks the stage uses (e.g.
// lit_surface.glsl as source string 1, the next as 2), then the file after `#line 1 0`, so the driver's
// line numbers for source 0 are the file's. Sources come from the copies embedded at build time, or from a folder on disk
// (--shader-dir) for editing without rebuilding.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/gl.h"

namespace sky {

struct EmbeddedShader {
  const char* name;
  const char* source;
};
extern const EmbeddedShader kEmbeddedShaders[];  // ends with {nullptr, nullptr}

// The source of shaders/<name>, from `dir` when it is not empty. Empty and `error` set on failure.
std::string loadShaderSource(const std::string& name, const std::string& dir, std::string& error);

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& o) noexcept;
  ShaderProgram& operator=(ShaderProgram&& o) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // Compiles and links; `fragmentChunks` and `vertexChunks` are shared files prepended, in
  // order, to the fragment and the vertex stage. On failure returns false and `error` names the
  // file and holds the driver's log (with the file's line numbers).
  bool build(const std::string& vertexName, const std::string& fragmentName,
             const std::vector<std::string>& fragmentChunks, const std::string& dir, std::string& error,
             const std::vector<std::string>& vertexChunks = {});
  void use() const { glUseProgram(id_); }
  void release();  // deletes the program (a no-op on a lost context)

  GLint uniform(const char* name) const;
  void set(const char* name, float v) const { glUniform1f(uniform(name), v); }
  void set(const char* name, int v) const { glUniform1i(uniform(name), v); }
  void set(const char* name, const glm::vec2& v) const { glUniform2f(uniform(name), v.x, v.y); }
  void set(const char* name, const glm::vec3& v) const { glUniform3f(uniform(name), v.x, v.y, v.z); }
  void set(const char* name, const glm::vec4& v) const { glUniform4f(uniform(name), v.x, v.y, v.z, v.w); }
  void set(const char* name, const glm::mat4& m) const;
  void set(const char* name, const glm::mat3& m) const;

 private:
  GLuint id_ = 0;
  mutable std::unordered_map<std::string, GLint> uniforms_;
};

}  // namespace sky
