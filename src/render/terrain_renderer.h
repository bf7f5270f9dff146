// Draws terrain tiles: one vertex buffer per tile, one index buffer shared by all, each tile
// drawn relative to the camera (its origin minus the camera position, computed in double), so
// nothing jitters however far from the world origin the flight goes.
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>

#include "core/math/camera.h"
#include "core/terrain/terrain.h"
#include "render/gl.h"
#include "render/lighting.h"
#include "render/shader_program.h"

namespace sky {

struct DrawStats {
  int drawCalls = 0;
  long long triangles = 0;
};

class TerrainRenderer {
 public:
  TerrainRenderer() = default;
  ~TerrainRenderer();
  TerrainRenderer(const TerrainRenderer&) = delete;
  TerrainRenderer& operator=(const TerrainRenderer&) = delete;

  // Deletes every GL object it holds; run when the context is lost (the calls are then
  // ignored), so a restored context starts from nothing. init() starts with it.
  void release();
  // Creates the GL objects: once at start, and again after a lost context is restored.
  bool init(const TerrainParams& params, const std::string& shaderDir, std::string& error);
  void upload(const TileMesh& mesh);
  void remove(const TileKey& key);
  void clear();  // frees every tile (new seed)
  DrawStats draw(const Camera& camera, const Lighting& light, double seconds, bool wireframe);
  std::size_t tileCount() const { return tiles_.size(); }
  bool hasTile(const TileKey& key) const { return tiles_.count(key) != 0; }
  static bool wireframeSupported() { return SKY_GL_HAS_POLYGON_MODE != 0; }

 private:
  struct GpuTile {
    GLuint vao = 0, vbo = 0;
    glm::dvec3 origin{0.0};
    double size = 0.0;
    float minHeight = 0.0f, maxHeight = 0.0f;
  };
  void releaseTile(GpuTile& t);

  ShaderProgram program_;
  GLuint indexBuffer_ = 0;
  GLsizei indexCount_ = 0;
  double wavePeriod_ = 256.0;  // metres
  std::unordered_map<TileKey, GpuTile, TileKeyHash> tiles_;
};

}  // namespace sky
