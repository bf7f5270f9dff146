// Everything the app draws with GL, and the GL context's life: the terrain, the plane, the
// sky, the lighting they share and the HUD's GL side. Made at start, released when the
// context is lost (the calls are then ignored), made again when it comes back.
#pragma once

#include <string>
#include <vector>

#include "core/flight/flight_model.h"
#include "core/math/camera.h"
#include "core/sky/air_tables.h"
#include "core/sky/night.h"
#include "core/sky/sky_model.h"
#include "core/terrain/terrain_changes.h"
#include "core/terrain/view_range.h"
#include "render/aerial_textures.h"
#include "render/aircraft_renderer.h"
#include "render/lighting.h"
#include "render/map_texture.h"
#include "render/runway_light_renderer.h"
#include "render/shadow_maps.h"
#include "render/sky_renderer.h"
#include "render/terrain_renderer.h"
#include "render/tree_renderer.h"

namespace sky {

// What one frame shows.
struct SceneView {
  const Camera& camera;
  const TerrainDrawList& terrain;     // the terrain pipeline's draw list
  const FlightState* aircraft;        // nullptr: not drawn (cockpit view)
  double seconds;                     // simulated time (the waves)
  TerrainStyle terrainStyle;
  // The sun's shadows this frame: the cascades and, for each, the terrain patches its light
  // sees (TerrainPipeline::drawList with the cascade's casters). Null: no shadows.
  const ShadowSetup* shadows = nullptr;
  const std::vector<TerrainDrawList>* casters = nullptr;
  // The forests' bands (--trees low or high); null: no trees drawn.
  const TreeBands* trees = nullptr;
  // The plane whose landing light shines (after sunset, in either view); null: none.
  const FlightState* landingLight = nullptr;
  // The runways' lights near the camera (drawn once the sun is low); null: none.
  const std::vector<RunwayLight>* runwayLights = nullptr;
};

class SceneRenderer {
 public:
  SceneRenderer() = default;
  ~SceneRenderer() { release(); }
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  bool init(const TerrainParams& terrain, const std::string& shaderDir, std::string& error);
  void release();

  // --air fog: sun, ambient, fog colour and the gradient sky's cube map, for a time of day.
  void setSky(const SkyState& sky);
  // --air scattering: the lighting, the sky cube map and the aerial perspective, all from the
  // atmosphere's tables.
  void setAir(const AirTables& tables, SkyCubemap sky);
  // The moon and the stars at `hours`: the moon lights the land once the sun is down
  // (core/sky/night.h's keyLight), with either sky.
  void setNight(const Moon& moon, double hours);
  // The light the land is lit and shadowed by now: the sun's direction, or the moon's at night.
  const glm::vec3& lightDirection() const { return lighting_.sunDirection; }
  bool litByMoon() const { return litByMoon_; }
  void setFog(const ViewRange& range);  // the fog's distances, or the world's edge band
  void applyTerrain(TerrainChanges& changes) {
    trees_.apply(changes);  // copies the trees before the terrain takes the tiles
    terrain_.apply(changes);
  }

  // Clears the framebuffer and draws the scene (the sky last). Nothing for a 0 x 0 one. The draw
  // calls and triangles count the trees too; treeStats() has theirs alone.
  DrawStats draw(const glm::ivec2& framebuffer, const SceneView& view);
  const TreeDrawStats& treeStats() const { return trees_.stats(); }
  // The HUD's GL side, around ImGui's frame.
  void beginHud();
  void drawHud();
  // The map window's picture as a texture for ImGui (0 while the map has none).
  GLuint mapPicture(const WorldMap& map) { return map_.of(map); }

  const std::string& driverName() const { return driver_; }  // "renderer / version"
  static bool wireframeSupported() { return TerrainRenderer::wireframeSupported(); }

 private:
  TerrainRenderer terrain_;
  TreeRenderer trees_;
  std::vector<glm::mat4> lights_;  // this frame's cascades' light transforms (the trees' shadows)
  SkyRenderer sky_;
  AircraftRenderer aircraft_;
  RunwayLightRenderer runwayLights_;
  MapTexture map_;
  AerialTextures aerial_;
  ShadowMaps shadows_;
  void light();  // lighting_'s light from sun_ and moon_

  Lighting lighting_;
  SkyState sun_ = skyAt(15.5);  // the sky's last state: the sun's direction and colour, the ambient
  Moon moon_;
  bool litByMoon_ = false;
  ViewRange range_;
  std::string driver_;
  bool hud_ = false;
};

}  // namespace sky
