// Draws terrain tiles: a cache of GPU tiles keyed by tile, filled and emptied by the changes
// the terrain pipeline (core/terrain/terrain_pipeline.h) hands over, drawing the tiles its
// draw list names. One vertex buffer per tile, one index buffer shared by all, each tile
// drawn relative to the camera (its origin minus the camera position, computed in double), so
// nothing jitters however far from the world origin the flight goes.
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>

#include "core/math/camera.h"
#include "core/terrain/terrain_changes.h"
#include "render/gl.h"
#include "render/lighting.h"
#include "render/shader_program.h"

namespace sky {

struct DrawStats {
  int drawCalls = 0;
  long long triangles = 0;
  static constexpr int kLevels = 12;
  int patchesPerLevel[kLevels] = {};  // the last counts that level and coarser ones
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
  // Evicts, then uploads, as the pipeline said this frame.
  void apply(TerrainChanges& changes);
  // Draws the patches of `list` that it holds, each with its morph range.
  DrawStats draw(const TerrainDrawList& list, const Camera& camera, const Lighting& light, double seconds,
                 bool wireframe);
  static bool wireframeSupported() { return SKY_GL_HAS_POLYGON_MODE != 0; }

 private:
  struct GpuTile {
    GLuint vao = 0, vbo = 0;
    glm::dvec3 origin{0.0};
  };
  void upload(const TileMesh& mesh);
  void remove(const TileKey& key);
  void clear();
  void releaseTile(GpuTile& t);

  ShaderProgram program_;
  GLuint indexBuffer_ = 0;
  GLsizei indexCount_ = 0;
  double wavePeriod_ = 256.0;  // metres
  std::unordered_map<TileKey, GpuTile, TileKeyHash> tiles_;
};

}  // namespace sky
