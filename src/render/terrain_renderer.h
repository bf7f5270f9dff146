// Draws the terrain: a cache of GPU tiles keyed by tile, filled and emptied by the changes the
// terrain pipeline (core/terrain/terrain_pipeline.h) hands over, drawing the patches its draw
// list names. Every tile lives as one layer of RGBA32UI texels (core/terrain/tile_texels.h)
// in a texture-array page; all patches share one grid mesh, and each page's patches in view
// are one instanced draw call, the instance carrying the patch's offset from the camera
// (computed in double, so nothing jitters however far from the world origin the flight goes),
// its cell size, its layer and its morph range. Draw calls are the pages in use, not the
// patches: a handful at any view distance.
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/math/camera.h"
#include "core/terrain/airfields.h"
#include "core/terrain/terrain_changes.h"
#include "core/terrain/terrain_preset.h"
#include "core/terrain/tile_texels.h"
#include "render/gl.h"
#include "render/lighting.h"
#include "render/shader_program.h"

namespace sky {

// How the terrain is drawn this frame.
struct TerrainStyle {
  TerrainPreset preset = TerrainPreset::Classic;  // the world's: its beach, and close-up detail (continents)
  bool detail = true;                             // procedural close-up detail on the ground (--detail)
  bool wireframe = false;
  const std::vector<Airfield>* airfields = nullptr;  // near the camera: their runways are painted (the nearest kRunways)
};

struct DrawStats {
  int drawCalls = 0;        // the view's (terrain, plane)
  int shadowDrawCalls = 0;  // the shadow pass's, every cascade
  long long triangles = 0;
  static constexpr int kLevels = 12;
  int patchesPerLevel[kLevels] = {};  // the last counts that level and coarser ones
  double terrainBytes = 0.0;          // GPU memory the terrain holds: pages, grid, instances
  int runwayLights = 0;               // the runways' lights drawn (render/runway_light_renderer.h): one draw call
};

class TerrainRenderer {
 public:
  static constexpr int kRunways = 4;  // runways painted at once: terrain.frag's uRunway[]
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
                 const TerrainStyle& style);
  // Draws the casters' depth as the light sees them (the shadow pass, render/shadow_maps.h):
  // the same morphing surface the camera sees. Returns the draw calls.
  int drawDepth(const TerrainDrawList& casters, const Camera& camera, const glm::mat4& lightViewProjection);
  static bool wireframeSupported() { return SKY_GL_HAS_POLYGON_MODE != 0; }

 private:
  // terrain.frag's runways: the nearest kRunways of `airfields` (none: null).
  void setRunways(const std::vector<Airfield>* airfields, const Camera& camera);
  struct Slot {
    int page = 0, layer = 0;
    glm::dvec3 origin{0.0};
    int level = 0;
  };
  struct Page {
    GLuint texture = 0;
    std::vector<int> freeLayers;  // a stack: the lowest layer on top
  };
  // Per patch, per draw (shaders/terrain.vert): aPatch, aMorph.
  struct Instance {
    float offsetX, offsetZ, cellSize, layer;  // origin minus camera (metres), metres, layer
    float morphStart, morphEnd, waveX, waveZ; // metres; the origin's place in the wave period
  };

  // Fills the instance buffer with the patches of `list` it holds, by page; then draws them.
  DrawStats collect(const TerrainDrawList& list, const Camera& camera);
  void drawPages(const ShaderProgram& program, DrawStats& stats);
  void upload(const TileMesh& mesh);
  void remove(const TileKey& key);
  void clear();
  Slot allocate();
  double bytesHeld() const;

  ShaderProgram program_;
  ShaderProgram depthProgram_;  // terrain.vert with shadow_depth.frag
  TerrainParams params_;
  GLuint vao_ = 0, gridBuffer_ = 0, indexBuffer_ = 0, instanceBuffer_ = 0;
  GLsizei indexCount_ = 0;
  std::size_t instanceCapacity_ = 0;  // instances the instance buffer holds
  int layersPerPage_ = 256;
  double wavePeriod_ = 4096.0;  // metres: the waves' and the noise's (shaders/surface_noise.glsl)
  std::vector<Page> pages_;    // a page with no texture is unused
  std::unordered_map<TileKey, Slot, TileKeyHash> tiles_;
  std::vector<TileTexel> texels_;  // scratch for uploads
  std::vector<std::vector<Instance>> byPage_;
};

}  // namespace sky
