// What one frame shows about the world and the program: the HUD draws it, the --stats file
// and the page's Module.skyscapeStats() are its JSON. One struct, so the two never disagree.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/report/stats.h"

namespace sky {

struct FrameReport {
  // Frames and timing (real time, for people; tests judge the simulated fields).
  long long frames = 0;
  double meanFrameMs = 0, worstFrameMs = 0, lastFrameMs = 0;
  FrameTimer::Recent recent;  // the last second: mean frames per second, worst frame
  std::array<float, FrameTimer::kHistory> frameHistoryMs{};
  std::string renderer;  // the GL driver's name
  int width = 0, height = 0;  // framebuffer pixels

  // The world.
  std::uint32_t seed = 0;
  std::string terrain;                // the preset's name (core/terrain/terrain_preset.h)
  std::string flight;                 // the flight model's name (core/flight/flight_preset.h)
  std::string hudLayout;              // what the HUD showed last frame: full, compact or hidden
  std::vector<double> hudRect;        // its panel's left, top, width, height in pixels (zeros: hidden)
  bool touchScreen = false;           // the HUD's hints are for fingers
  double angleOfAttackDeg = 0;        // aero
  double rotateSpeed = 0;             // aero: m/s at which a take-off roll pulls up (FlightParams)
  bool stalled = false, stallWarning = false;  // aero: past the stall, or close to it
  double timeOfDay = 0, simTime = 0;  // hours; seconds simulated
  double moonAge = 0;                 // days since the new moon
  // The allocator's heap in use (MB, core/report/heap.h) at the first frame of each simulated
  // minute from the start (minute 1, 2, ...); empty where the allocator tells nothing (the page).
  std::vector<double> heapMBByMinute;
  std::string light;                  // what lights the land: sun or moon (core/sky/night.h)
  glm::dvec3 position{0.0};           // the plane, metres
  double speed = 0, headingDeg = 0, pitchDeg = 0, rollDeg = 0, verticalSpeed = 0, throttle = 0;
  double groundHeight = 0;            // the surface under the plane (terrain or sea)
  long long tileX = 0, tileZ = 0;
  bool boost = false, crashed = false, paused = false, mouseCaptured = false, cockpit = false;
  std::string crashCause;             // while crashed: terrain, sea, tree or landing ("" otherwise)
  // The aero model's wheels (core/flight/flight_model.h): rolling on them, the landings since the
  // start, and the last touchdown: a landing or not, where ("Lindunis 18/36"; "" off the
  // runways), sinking how fast (m/s), banked how far (degrees), how fast (m/s), how far off the
  // centre line (m); the softest landing so far (m/s; < 0: none) and where.
  bool onGround = false;
  int landings = 0;
  bool brakes = false;  // held in the last step (B, the page's touch button, a script)
  bool landed = false;
  std::string touchdownAt;
  double touchdownSinkRate = 0, touchdownBankDeg = 0, touchdownSpeed = 0, touchdownCentreline = 0;
  double bestSinkRate = -1;
  std::string bestLanding;
  double landingRecord = -1;  // the softest landing of every run on `airfield`'s runway (m/s; < 0: none)
  // The sound: playing, muted, recording (--audio-out) or off (no device, or an automation run
  // without --volume); the volume (0-100) and the seconds of sound made since the start.
  std::string audio;
  int volume = 0;
  double audioSeconds = 0;
  glm::dvec3 cameraPosition{0.0};
  // The nearest airfield within 30 km (core/terrain/airfields.h): its name and runway
  // ("Lindunis 18/36"; "" when none), the metres to its runway's centre and the compass bearing
  // there from the plane, and how many runways the terrain paints this frame.
  std::string airfield;
  double airfieldDistance = 0, airfieldBearingDeg = 0, airfieldElevation = 0;
  // Its landing hint (core/terrain/approach.h), within kApproachHintReach of the threshold: the
  // end to land on ("Lindunis 18"; "" when none), metres to its threshold, above the glide
  // path and right of the centre line, and the turn onto the line (degrees, + right).
  std::string approachRunway;
  double approachDistance = 0, approachAboveGlidePath = 0, approachOffCentreline = 0, approachTurnDeg = 0;
  int runways = 0;
  int runwayLights = 0;  // the runways' lights drawn this frame (none by day)
  // The map (N, app/map_window.h): shown or not, its picture whole and of the span asked for
  // (metres across), the airfields it drew and where (HUD pixels: the middle of each runway),
  // the picture's left, top and side (HUD pixels), the track's points; and the runway the flight started lined up on ("" for none).
  bool mapShown = false, mapReady = false;
  // The start panel (app/start_panel.h): up or not, and the middles of its buttons (HUD pixels).
  bool startPanel = false;
  std::vector<std::pair<std::string, glm::dvec2>> startButtons;
  std::vector<std::pair<std::string, glm::dvec2>> hudButtons;  // the HUD panel's buttons' centres, pixels
  double mapSpan = 0;
  std::vector<std::pair<std::string, glm::dvec2>> mapFields;
  std::vector<double> mapPicture;
  int mapTrack = 0;
  std::string startRunway;

  // Terrain and drawing.
  int workers = 0;
  std::size_t tiles = 0, pendingTiles = 0;
  double worstTerrainMs = 0;  // main-thread terrain time in the worst frame since the first view
  long long holeFrames = 0;   // frames with a tile missing on the ground track ahead
  long long loadedFrame = 0;  // the frame whose view first had every wanted tile drawn (0: not yet)
  // The first frame whose view had no hole, coarse patches standing in (0: not yet), and the
  // seconds from the world's start (or seed change) to it: a person's clock, for figures only.
  long long coveredFrame = 0;
  double coveredSeconds = 0;
  int drawCalls = 0;
  long long triangles = 0;
  double terrainMB = 0;              // GPU memory the terrain holds (MiB)
  bool lod = false;                  // the quadtree level of detail is on
  bool detail = false;               // the ground's close-up detail is on (the setting)
  std::string air;                   // scattering or fog (core/sky/air_preset.h)
  // The sun's shadows: the quality drawn (auto resolved: off, low or high), this frame's cascades
  // (0 when off or the sun is down) and the shadow pass's draw calls (not in drawCalls).
  std::string shadows;
  int shadowCascades = 0;
  int shadowDrawCalls = 0;
  std::vector<int> shadowPatches;  // terrain patches each cascade's shadow pass draws
  // The forests: the quality drawn (auto resolved: off, low or high), the trees drawn this frame
  // as meshes and as cards, their draw calls in the view (in drawCalls too) and in the shadow
  // pass (in shadowDrawCalls too), their triangles (in triangles too), and their memory (MiB).
  std::string trees;
  int treeMeshInstances = 0, treeCardInstances = 0, treeDrawCalls = 0, treeShadowDrawCalls = 0;
  long long treeTriangles = 0;
  double treeMB = 0;
  // --air scattering, a person's clock: the atmosphere's own tables and the clouds (once), the last bake of the
  // sky, the aerial perspective and the sky cube map (at start, on a new time of day, altitude
  // band or view distance), and how many bakes there were.
  double airSetupMs = 0, airBakeMs = 0;
  // The flight's recording (core/sim/replay.h): a hash of the flight state's bits, the steps
  // recorded, and while a recording is replayed, its next step and its steps in all.
  std::string stateHash;
  long long recordedSteps = 0, replayStep = -1, replaySteps = 0;
  bool replayEnded = false;  // a replay ended, and nothing has started since
  // The run's start (core/report/startup_log.h): each step's name and when it ended (ms).
  std::vector<std::pair<std::string, double>> startupMs;
  long long airBakes = 0;
  double airAltitude = 0;  // metres: the eye's altitude the air's tables in use were baked for
  std::vector<int> patchesPerLevel;  // terrain patches drawn, by level (finest first)
  int patches() const {
    int n = 0;
    for (const int p : patchesPerLevel) n += p;
    return n;
  }

  std::string message;  // for the person, e.g. where the last screenshot went

  double heightAboveGround() const { return position.y - groundHeight; }
};

// The fields tests and tools read, as one JSON object.
std::string toJson(const FrameReport& r);

}  // namespace sky
