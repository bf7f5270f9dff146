#include "render/scene_renderer.h"

#include <algorithm>
#include <utility>

#include <glm/common.hpp>  // smoothstep

#include "render/frame.h"
#include "render/imgui_renderer.h"

namespace sky {

bool SceneRenderer::init(const TerrainParams& terrain, const std::string& shaderDir, std::string& error) {
  release();
  if (!terrain_.init(terrain, shaderDir, error)) return false;
  if (!trees_.init(terrain, shaderDir, error)) return false;
  if (!sky_.init(shaderDir, error)) return false;  // re-uploads the last baked sky
  lighting_.skyTexture = sky_.texture();           // the fog takes the sky's colour
  aerial_.init();                                  // re-uploads the last tables
  shadows_.ensure(0, 1);                           // the stand-in until a frame has cascades
  lighting_.shadowTexture = shadows_.texture();
  lighting_.aerialInscatter = aerial_.inscatter();
  lighting_.aerialTransmittance = aerial_.transmittance();
  if (!aircraft_.init(shaderDir, error)) return false;
  if (!runwayLights_.init(shaderDir, error)) return false;
  driver_ = glRendererName();
  hud_ = imguiRendererInit();
  if (!hud_) {
    error = "cannot initialise the HUD renderer";
    return false;
  }
  return true;
}

void SceneRenderer::release() {
  if (hud_) imguiRendererShutdown();
  hud_ = false;
  terrain_.release();
  trees_.release();
  sky_.release();
  aerial_.release();
  shadows_.release();
  aircraft_.release();
  runwayLights_.release();
  map_.release();
}

void SceneRenderer::setSky(const SkyState& sky) {
  sun_ = sky;
  lighting_.fogColour = sky.horizonColour;
  lighting_.scattering = false;
  lighting_.airExposure = static_cast<float>(kAirExposure);
  sky_.setSky(sky);  // bakes the cube map: its horizon is this fog colour
  light();
  setFog(range_);
}

void SceneRenderer::setAir(const AirTables& tables, SkyCubemap sky) {
  sun_ = tables.state;
  lighting_.fogColour = tables.state.horizonColour;
  lighting_.scattering = true;
  lighting_.aerialReach = static_cast<float>(tables.distance);
  lighting_.airExposure = static_cast<float>(kAirExposure * tables.exposure);
  aerial_.set(tables);
  sky_.setCubemap(std::move(sky));
  light();
  setFog(range_);
}

void SceneRenderer::setNight(const Moon& moon, double hours) {
  moon_ = moon;
  sky_.setNight(moon, worldToStars(hours));
  light();
}

void SceneRenderer::light() {
  const KeyLight key = keyLight(sun_, moon_);
  lighting_.sunDirection = key.direction;
  lighting_.sunColour = key.colour;
  lighting_.ambient = key.ambient;
  litByMoon_ = key.moon;
  sky_.setSun(sun_.sunDirection);
}

void SceneRenderer::setFog(const ViewRange& range) {
  range_ = range;
  lighting_.fogStart = static_cast<float>(lighting_.scattering ? range.edgeStart : range.fogStart);
  lighting_.fogEnd = static_cast<float>(lighting_.scattering ? range.edgeEnd : range.fogEnd);
}

DrawStats SceneRenderer::draw(const glm::ivec2& framebuffer, const SceneView& view) {
  if (framebuffer.x <= 0 || framebuffer.y <= 0) return {};  // minimised: nothing to draw into
  // The shadow pass first: each cascade's casters into its layer.
  const bool shadows = view.shadows && view.casters && !view.shadows->cascades.empty();
  const int cascades = shadows ? std::min(static_cast<int>(view.shadows->cascades.size()), kMaxShadowCascades) : 0;
  shadows_.ensure(cascades, shadows ? view.shadows->resolution : 1);
  lighting_.shadowTexture = shadows_.texture();
  lighting_.shadows = shadows ? *view.shadows : ShadowSetup{};
  lighting_.shadows.cascades.resize(static_cast<std::size_t>(cascades));
  // This frame's trees: the view's, and the first cascades' casters'.
  static const TerrainDrawList kNoPatches;
  lights_.clear();
  for (int i = 0; i < cascades; ++i) lights_.push_back(view.shadows->cascades[static_cast<std::size_t>(i)].lightViewProjection);
  trees_.prepare(view.trees ? view.terrain : kNoPatches, shadows && view.trees ? view.casters : nullptr, lights_,
                 view.camera, view.trees ? *view.trees : TreeBands{});
  int shadowCalls = 0;
  for (int i = 0; i < cascades && i < static_cast<int>(view.casters->size()); ++i) {
    const glm::mat4& light = view.shadows->cascades[static_cast<std::size_t>(i)].lightViewProjection;
    shadows_.begin(i);
    shadowCalls += terrain_.drawDepth((*view.casters)[static_cast<std::size_t>(i)], view.camera, light);
    shadowCalls += trees_.drawDepth(i, light);
    if (view.aircraft) {
      aircraft_.drawDepth(view.camera, light, *view.aircraft);
      ++shadowCalls;
    }
    shadows_.end();
  }
  lighting_.landingLight = view.landingLight != nullptr;
  if (view.landingLight) {
    // Under the nose, pointing along it and 5 degrees down.
    const glm::dquat body = view.landingLight->orientation;
    lighting_.lampPosition = view.camera.relative(view.landingLight->position + body * glm::dvec3(3.0, -0.4, 0.0));
    lighting_.lampDirection = glm::vec3(glm::normalize(body * glm::dvec3(1.0, -0.087, 0.0)));
  }
  beginFrame(framebuffer, lighting_.fogColour);
  DrawStats stats = terrain_.draw(view.terrain, view.camera, lighting_, view.seconds, view.terrainStyle);
  stats.shadowDrawCalls = shadowCalls;
  trees_.draw(view.camera, lighting_);
  stats.drawCalls += trees_.stats().drawCalls;
  stats.triangles += trees_.stats().triangles;
  if (view.aircraft) {
    aircraft_.draw(view.camera, lighting_, *view.aircraft);
    stats.drawCalls += 1;
    stats.triangles += aircraft_.triangleCount();
  }
  sky_.draw(view.camera, framebuffer.y);  // fills only what the terrain and the plane left empty
  if (view.runwayLights) {
    // After the sky, added to the view: on from a little before sunset, full once the sun is down.
    const float brightness = 1.0f - glm::smoothstep(-0.03f, 0.08f, sun_.sunDirection.y);
    stats.runwayLights = runwayLights_.draw(*view.runwayLights, view.camera, framebuffer.y, brightness, view.seconds);
    stats.drawCalls += stats.runwayLights > 0;
  }
  return stats;
}

void SceneRenderer::beginHud() { imguiRendererNewFrame(); }
void SceneRenderer::drawHud() { imguiRendererDraw(); }

}  // namespace sky
