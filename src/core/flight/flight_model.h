// FlightModel: a plane over a height field, crash and respawn, flown by one of two models: the
// original design's arcade model (thrust, per-second drag, body-rate steering, bank-to-turn) or
// the aero model (aerodynamics.h: gravity, lift, drag, stalls).
//
// Conventions used by all of core/:
//   - Y is up; lengths in metres, time in seconds, angles in radians (degrees only for the HUD).
//   - The front vector from yaw and pitch:
//       Dx = cos(pitch) cos(yaw), Dy = sin(pitch), Dz = cos(pitch) sin(yaw)
//     so yaw 0 faces +X and yaw +90 deg faces +Z; right = front x up (+Z at yaw 0).
//   - Positions are glm::dvec3: the world is endless and doubles stay exact to well under
//     a millimetre 1e8 m from the origin.
//   - Orientation is a quaternion taking body axes to world axes: body +X is the nose,
//     body +Y the top of the plane, body +Z the right wing. Yaw/pitch/roll are derived from
//     it for the HUD only; steering never goes through Euler angles, so loops work.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>

#include <glm/glm.hpp>             // dvec3
#include <glm/gtc/quaternion.hpp>  // dquat

#include "core/config/named.h"
#include "core/flight/aerodynamics.h"   // the aero model's parameters
#include "core/flight/flight_preset.h"

namespace sky {

// Terrain height in metres at world (x, z). An empty query means open sea.
using GroundQuery = std::function<double(double x, double z)>;

constexpr double kSeaLevel = 0.0;  // metres; water is as solid as rock for the plane
// Metres from the plane's origin down to the bottom of its wheels (aircraft_mesh.h draws them there).
constexpr double kGearHeight = 1.2;

// What the plane collides with besides the surface (the forests' trees): true when the point is
// inside something, grown by `margin` metres. `reach` is how far above the surface anything can
// be: higher points are not asked. An empty query means nothing stands on the ground.
struct ObstacleQuery {
  std::function<bool(const glm::dvec3& p, double margin)> hit;
  double reach = 0.0;
};

// Where the aero model's wheels may touch down (the airfields' runways): the runway under
// (x, z), if there is one, as the centre of its paved strip (which names it), the metres from its
// centre line and whether (x, z) is on the paved strip or only on the levelled ground around it.
// An empty query: nowhere, so every touchdown is a crash.
struct RunwayContact {
  glm::dvec2 centre{0.0};
  double centreline = 0.0;  // metres from the centre line
  bool paved = false;
};
using RunwayQuery = std::function<bool(double x, double z, RunwayContact& out)>;

// What the last crash hit: `landing` is a touchdown on a runway too hard, too fast, banked or
// nose first (FlightState::touchdown says which).
enum class CrashCause : std::uint8_t { None, Terrain, Sea, Tree, Landing };
inline constexpr Named<CrashCause> kCrashCauses[] = {{CrashCause::None, ""},
                                                     {CrashCause::Terrain, "terrain"},
                                                     {CrashCause::Sea, "sea"},
                                                     {CrashCause::Tree, "tree"},
                                                     {CrashCause::Landing, "landing"}};
inline const char* crashCauseName(CrashCause cause) { return nameIn(kCrashCauses, cause); }

// What the plane collides with: max(ground(x, z), sea level).
double surfaceHeight(const GroundQuery& ground, double x, double z);

// Level-flight orientation turned by yaw (right is positive), then pitch (nose up is
// positive), then roll (right wing down is positive); radians.
glm::dquat orientationFromAngles(double yaw, double pitch, double roll);

// Control inputs for one step, already combined from keys, mouse and gamepad by the app.
// Each axis is in [-1, 1] (values outside are clamped, non-finite ones read as 0).
struct FlightInput {
  double throttle = 0.0;  // W = +1 (thrust), S = -1 (air brake)
  double yaw = 0.0;       // D = +1 turns right
  double pitch = 0.0;     // +1 raises the nose
  double roll = 0.0;      // +1 lowers the right wing
  bool boost = false;     // afterburner: full throttle at boostMultiplier times the thrust
  double lever = -1.0;    // aero: puts the throttle lever here (0..1, a slider); < 0: W / S move it
  bool brakes = false;    // aero, on the ground: the wheel brakes (B)
};

struct FlightParams {
  // Speed follows dv/dt = thrustAccel * throttle - drag * v, with drag = dragPerSecond()
  // chosen so that full throttle settles exactly at topSpeed. Integrated in closed form,
  // so the result does not depend on the step size. Releasing the throttle lets the
  // speed decay by exp(-drag * t): 10 % per second with the defaults.
  double thrustAccel = 12.0;     // m/s^2 at full throttle
  double topSpeed = 120.0;       // m/s reached at full throttle
  double boostMultiplier = 2.0;  // multiplies thrust, hence also the top speed (240 m/s)
  double minSpeed = 25.0;        // m/s; the plane never slows below this (no hovering)
  double cruiseSpeed = 50.0;     // m/s at spawn and respawn

  double yawRate = glm::radians(40.0);    // rad/s at full yaw input
  double pitchRate = glm::radians(60.0);  // rad/s at full pitch input
  double rollRate = glm::radians(120.0);  // rad/s at full roll input
  // Bank-to-turn: heading turns at bankTurnRate * sin(bank), bank being how far the right
  // wing points below the horizon, so a banked plane turns with no rudder (30 deg/s at 90 deg).
  double bankTurnRate = glm::radians(30.0);

  double crashClearance = 0.5;      // m; flying closer than this to the surface is a crash
  double sweepSpacing = 1.0;        // m between ground checks along one step's path
  double respawnDelay = 2.0;        // s from crash to automatic respawn
  double respawnClearance = 60.0;   // m above the highest surface under and ahead of the plane
  // m along the heading that must be clear after respawn: 12 s at cruise speed, so that a respawn
  // in the continents' ranges (slopes to 45 degrees) does not face a wall a few seconds on.
  double respawnLookAhead = 600.0;

  double dragPerSecond() const { return thrustAccel / topSpeed; }

  // Which model flies: the arcade one above (classic) or aero (aerodynamics.h), whose stick
  // rates are yawRate, pitchRate and rollRate too, and which respawns at cruiseSpeed.
  FlightPreset model = FlightPreset::Classic;
  AeroParams aero;
  bool levelAssist = true;  // aero: released controls level the wings and hold the flight path

  // Aero: the landing gear. The wheels are gearHeight below the plane's origin. They touch down
  // as a landing on a runway's paved strip sinking at most maxSinkRate, banked at most
  // maxTouchdownBank, the nose no lower than minTouchdownPitch nor higher than maxTouchdownPitch
  // (the tail), no faster than maxTouchdownSpeed; any other touch of the ground is a crash. On
  // the ground the plane rolls on its wheels along its nose, the nose wheel steered by the
  // rudder (A / D), slowed by rolling friction and the brakes (B, shares of the weight), and
  // leaves the ground when its lift carries it.
  double gearHeight = kGearHeight;                       // m
  double maxSinkRate = 3.0;                              // m/s
  double maxTouchdownBank = glm::radians(8.0);
  double minTouchdownPitch = glm::radians(-3.0);
  double maxTouchdownPitch = glm::radians(12.0);         // the tail touches beyond maxGroundPitch
  double maxTouchdownSpeed = 50.0;                       // m/s
  double rollingFriction = 0.03;
  double brakeFriction = 0.35;
  double steeringRate = glm::radians(25.0);              // rad/s at full rudder, above 5 m/s
  double maxGroundPitch = glm::radians(12.0);            // the tail touches beyond this
  double noseSettleRate = glm::radians(3.0);             // rad/s the nose comes down with the stick released
  double runwayExcursionSpeed = 10.0;                    // m/s: rolling off the levelled ground faster is a crash
  double rotateSpeed = 30.0;  // m/s: where the HUD says to pull up on the take-off roll (it lifts off at about 33)
};

// The last time the wheels met the ground, as the landing's figures.
struct Touchdown {
  bool landed = false;       // a landing (false: it was a crash, or there was none yet)
  bool onRunway = false;     // on a runway's paved strip
  glm::dvec2 runway{0.0};    // that runway's centre (RunwayContact::centre)
  double sinkRate = 0.0;     // m/s, down
  double bank = 0.0;         // radians, either way
  double pitch = 0.0;        // radians, nose up
  double speed = 0.0;        // m/s
  double centreline = 0.0;   // metres from the centre line
  double time = 0.0;         // seconds flown (FlightModel's clock) when it happened
};

struct FlightState {
  glm::dvec3 position{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // body -> world (w, x, y, z)
  double speed = 0.0;                          // m/s along front()
  double throttle = 0.0;  // throttle applied in the last step, [-1, 1], for the HUD
  bool boost = false;     // afterburner lit in the last step
  bool crashed = false;
  double timeSinceCrash = 0.0;  // s; meaningful while crashed
  CrashCause crashCause = CrashCause::None;  // what it hit; meaningful while crashed
  // The aero model's own (the classic one flies along front() at `speed`):
  glm::dvec3 velocity{0.0};  // m/s, world axes
  glm::dvec3 bodyRate{0.0};  // rad/s about the nose, the top and the right wing
  double lever = 0.0;        // the throttle lever, 0..1, where W and S left it
  double angleOfAttack = 0.0;  // radians
  double heldPath = 0.0;       // radians: the climb angle the assist holds once the pitch input is released
  bool stalled = false;        // past either stall angle
  bool stallWarning = false;   // stalled, or close to the stall
  bool onGround = false;       // rolling on its wheels (after a landing)
  int landings = 0;            // since the flight began
  int touchdowns = 0;          // the wheels' touches of the ground since then, landings or not
  Touchdown touchdown;         // the last

  glm::dvec3 front() const;
  glm::dvec3 up() const;
  glm::dvec3 right() const;
  double yaw() const;             // radians, atan2(front.z, front.x)
  double pitch() const;           // radians, asin(front.y)
  double roll() const;            // radians, right wing down is positive
  double headingDegrees() const;  // yaw in degrees wrapped to [0, 360)
};

class FlightModel {
 public:
  explicit FlightModel(FlightParams params = {});

  // Level flight at cruise speed; heading in radians (same as yaw).
  void reset(glm::dvec3 position, double headingRadians);
  // Aero: standing on its wheels at `wheels` (a point on the ground), the lever closed.
  void park(glm::dvec3 wheels, double headingRadians);

  // Advances dt seconds (non-positive or non-finite dt does nothing; flight beyond 1 s per
  // call is dropped, as a stalled app should not fly blind). dt is split into sub-steps of
  // at most 1/60 s, and every sub-step's path is checked against the surface every
  // sweepSpacing metres, so no speed tunnels through a ridge wider than that. On contact
  // the plane stops ON the surface and counts down to respawn; inputs are ignored while
  // crashed.
  void step(const FlightInput& input, double dt, const GroundQuery& ground);

  // Lifts the plane to a safe height at its current x, z (clear of the terrain ahead too),
  // level, same heading, cruise speed. Called after the crash delay and by the R key.
  void respawn(const GroundQuery& ground);

  const FlightState& state() const { return state_; }
  const FlightParams& params() const { return params_; }
  glm::dvec3 front() const { return state_.front(); }
  glm::dvec3 up() const { return state_.up(); }
  glm::dvec3 right() const { return state_.right(); }
  double yaw() const { return state_.yaw(); }
  double pitch() const { return state_.pitch(); }
  double roll() const { return state_.roll(); }
  double verticalSpeed() const;  // m/s, climbing is positive
  glm::dvec3 velocity() const;   // m/s, world axes (the classic model flies along its nose)
  // Takes effect from the next step; a change of model levels the plane at cruise speed where it is.
  void setParams(const FlightParams& params);
  bool crashed() const { return state_.crashed; }
  // From the next step, the plane also crashes into these (the trees).
  void setObstacles(ObstacleQuery obstacles) { obstacles_ = std::move(obstacles); }
  // From the next step, the aero model's wheels may land here (the runways).
  void setRunways(RunwayQuery runways) { runways_ = std::move(runways); }
  double time() const { return time_; }  // seconds stepped since the start
  // Puts the plane in `state` at `time` (a recording's snapshot: core/sim/replay.h), as it was.
  void restore(const FlightState& state, double time) {
    state_ = state;
    time_ = time;
  }

 private:
  void flySubstep(const FlightInput& input, double dt, const GroundQuery& ground);
  void moveTo(const glm::dvec3& to, const GroundQuery& ground);  // straight there, unless the surface is in the way
  void crashAt(glm::dvec3 contact, double surface, CrashCause cause);
  void cruise();
  // Aero: the wheels meet the ground at `contact`: a landing (on the ground from now) or a crash.
  void touchDown(const glm::dvec3& contact, double surface);
  // Aero: a sub-step on the wheels.
  void rollSubstep(const FlightInput& input, double dt, const GroundQuery& ground);

  FlightParams params_;
  FlightState state_;
  ObstacleQuery obstacles_;
  RunwayQuery runways_;
  double time_ = 0.0;
};

}  // namespace sky
