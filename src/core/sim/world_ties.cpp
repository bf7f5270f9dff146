#include "core/sim/world_ties.h"

#include <cmath>
#include <utility>
#include <vector>

#include "core/terrain/airfields.h"
#include "core/terrain/forest.h"

namespace sky {

void connectWorld(Simulation& sim, const std::shared_ptr<const Terrain>& terrain, bool trees, double timeOfDay) {
  RecordedWorld world;
  world.seed = terrain->seed();
  world.terrain = terrain->params().preset;
  world.erosion = terrain->params().erosion;
  world.airfields = terrain->params().airfields;
  world.trees = trees;
  world.timeOfDay = timeOfDay;
  sim.beginRecording(world);
  sim.setGround([terrain](double x, double z) { return terrain->heightAt(x, z); });
  ObstacleQuery obstacles;
  if (trees) {
    obstacles.hit = [f = std::make_shared<const Forest>(terrain)](const glm::dvec3& p, double margin) { return f->hit(p, margin); };
    obstacles.reach = forest::kTallest;
  }
  sim.setObstacles(std::move(obstacles));
  sim.setRunways([terrain](double x, double z, RunwayContact& out) {
    thread_local std::vector<Airfield> fields;
    terrain->airfieldsNear(x, z, x, z, fields);
    for (const Airfield& f : fields) {
      const RunwayPlace place = runwayPlace(f, x, z);
      if (!place.flat) continue;
      out = {f.centre, std::abs(place.across), place.paved};
      return true;
    }
    return false;
  });
}

}  // namespace sky
