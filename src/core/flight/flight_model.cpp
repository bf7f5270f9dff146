#include "core/flight/flight_model.h"

#include <algorithm>  // clamp, max
#include <cmath>      // ceil, fmod, isfinite

// The flight's path uses no libm function whose last bit may differ between targets: a recorded
// flight replays to the same bits on the desktop and in the page.
#include "core/math/portable.h"

namespace sky {

namespace {

const glm::dvec3 kBodyFront{1.0, 0.0, 0.0};
const glm::dvec3 kBodyUp{0.0, 1.0, 0.0};
const glm::dvec3 kBodyRight{0.0, 0.0, 1.0};
const glm::dvec3 kWorldUp{0.0, 1.0, 0.0};

constexpr double kMaxSubstep = 1.0 / 60.0;      // s; keeps turns and the midpoint rule accurate
constexpr double kMaxStep = 1.0;                // s; a longer gap is a stalled app, not flight
constexpr double kRespawnSampleSpacing = 10.0;  // m between look-ahead checks at respawn

double cleanAxis(double value) { return std::isfinite(value) ? std::clamp(value, -1.0, 1.0) : 0.0; }

}  // namespace

double surfaceHeight(const GroundQuery& ground, double x, double z) {
  if (!ground) return kSeaLevel;
  const double h = ground(x, z);
  // A broken query must not put NaN or infinity into the plane's state.
  return std::isfinite(h) && h > kSeaLevel ? h : kSeaLevel;
}

glm::dquat orientationFromAngles(double yaw, double pitch, double roll) {
  // Positive yaw turns the nose from +X towards +Z, i.e. about -Y.
  return portable::angleAxis(yaw, -kWorldUp) * portable::angleAxis(pitch, kBodyRight) *
         portable::angleAxis(roll, kBodyFront);
}

glm::dvec3 FlightState::front() const { return orientation * kBodyFront; }
glm::dvec3 FlightState::up() const { return orientation * kBodyUp; }
glm::dvec3 FlightState::right() const { return orientation * kBodyRight; }

double FlightState::yaw() const {
  const glm::dvec3 f = front();
  return portable::atan2(f.z, f.x);
}

double FlightState::pitch() const { return portable::asin(std::clamp(front().y, -1.0, 1.0)); }

double FlightState::roll() const {
  // right.y = -sin(roll) cos(pitch), up.y = cos(roll) cos(pitch).
  return portable::atan2(-right().y, up().y);
}

double FlightState::headingDegrees() const {
  double degrees = std::fmod(glm::degrees(yaw()), 360.0);
  if (degrees < 0.0) degrees += 360.0;
  return degrees >= 360.0 ? 0.0 : degrees;  // -1e-20 + 360 rounds to 360
}

FlightModel::FlightModel(FlightParams params) : params_(params) { reset(glm::dvec3(0.0), 0.0); }

void FlightModel::reset(glm::dvec3 position, double headingRadians) {
  state_ = FlightState{};
  state_.position = position;
  state_.orientation = orientationFromAngles(headingRadians, 0.0, 0.0);
  cruise();
}

void FlightModel::park(glm::dvec3 wheels, double headingRadians) {
  state_ = FlightState{};
  state_.position = wheels + glm::dvec3(0.0, params_.gearHeight, 0.0);
  state_.orientation = orientationFromAngles(headingRadians, 0.0, 0.0);
  state_.onGround = params_.model == FlightPreset::Aero;
  if (!state_.onGround) cruise();  // the arcade model cannot stand still: it flies off at cruise speed
}

void FlightModel::setParams(const FlightParams& params) {
  const bool otherModel = params.model != params_.model;
  params_ = params;
  if (otherModel) state_.onGround = false;  // the arcade model has no wheels; aero flies on from here
  if (otherModel && !state_.crashed) {
    state_.orientation = orientationFromAngles(state_.yaw(), 0.0, 0.0);
    cruise();
  }
}

// Level at cruise speed; the aero model trimmed: flying along the nose's trimmed angle of
// attack, the lever where it holds the speed.
void FlightModel::cruise() {
  state_.speed = params_.cruiseSpeed;
  if (params_.model != FlightPreset::Aero) return;
  const LevelTrim trim = levelFlightTrim(params_.aero, params_.cruiseSpeed, state_.position.y);
  const double yaw = state_.yaw();
  state_.orientation = orientationFromAngles(yaw, trim.alpha, 0.0);  // the nose up by the angle of attack
  state_.velocity = params_.cruiseSpeed * glm::dvec3(portable::cos(yaw), 0.0, portable::sin(yaw));
  state_.bodyRate = glm::dvec3(0.0);
  state_.lever = trim.lever;
  state_.throttle = trim.lever;
  state_.angleOfAttack = trim.alpha;
  state_.heldPath = 0.0;  // level
  state_.stalled = state_.stallWarning = false;
}

glm::dvec3 FlightModel::velocity() const {
  return params_.model == FlightPreset::Aero ? state_.velocity : state_.speed * front();
}

double FlightModel::verticalSpeed() const {
  return params_.model == FlightPreset::Aero ? state_.velocity.y : state_.speed * front().y;
}

void FlightModel::step(const FlightInput& input, double dt, const GroundQuery& ground) {
  if (!std::isfinite(dt) || dt <= 0.0) return;
  if (state_.crashed) {
    state_.timeSinceCrash += dt;
    if (state_.timeSinceCrash >= params_.respawnDelay) respawn(ground);
    return;
  }
  const double lever = std::isfinite(input.lever) && input.lever >= 0.0 ? std::min(input.lever, 1.0) : -1.0;
  const FlightInput clean{cleanAxis(input.throttle), cleanAxis(input.yaw), cleanAxis(input.pitch),
                          cleanAxis(input.roll), input.boost, lever, input.brakes};
  dt = std::min(dt, kMaxStep);
  time_ += dt;
  const int substeps = static_cast<int>(std::ceil(dt / kMaxSubstep));
  for (int i = 0; i < substeps && !state_.crashed; ++i) {
    flySubstep(clean, dt / substeps, ground);
  }
}

void FlightModel::flySubstep(const FlightInput& input, double dt, const GroundQuery& ground) {
  if (params_.model == FlightPreset::Aero) {
    if (state_.onGround) {
      rollSubstep(input, dt, ground);
      return;
    }
    const glm::dvec3 moved = aeroSubstep(state_, input, dt, params_.aero, params_.pitchRate, params_.rollRate,
                                         params_.yawRate, params_.levelAssist);
    moveTo(state_.position + moved, ground);
    return;
  }
  const glm::dvec3 frontBefore = front();

  // Body rates: roll about the nose, pitch about the right wing, yaw about -top.
  const glm::dvec3 bodyRate(params_.rollRate * input.roll, -params_.yawRate * input.yaw,
                            params_.pitchRate * input.pitch);
  const double rate = glm::length(bodyRate);
  if (rate > 0.0) {
    state_.orientation = state_.orientation * portable::angleAxis(rate * dt, bodyRate / rate);
  }
  // Bank-to-turn: lift tilts with the wings, so the heading follows the bank.
  const double bankSine = -right().y;
  state_.orientation =
      portable::angleAxis(params_.bankTurnRate * bankSine * dt, -kWorldUp) * state_.orientation;
  state_.orientation = glm::normalize(state_.orientation);

  // dv/dt = a - k v solved exactly over dt; the distance is its integral.
  state_.throttle = input.boost ? 1.0 : input.throttle;
  state_.boost = input.boost;
  const double accel =
      params_.thrustAccel * state_.throttle * (input.boost ? params_.boostMultiplier : 1.0);
  const double drag = params_.dragPerSecond();
  const double settled = accel / drag;
  const double decay = portable::exp(-drag * dt);
  const double v0 = state_.speed;
  state_.speed = std::max(settled + (v0 - settled) * decay, params_.minSpeed);
  const double distance =
      std::max(settled * dt + (v0 - settled) * (1.0 - decay) / drag, params_.minSpeed * dt);

  // Midpoint front: second-order accurate along the arc the nose swept.
  moveTo(state_.position + glm::normalize(frontBefore + front()) * distance, ground);
}

void FlightModel::moveTo(const glm::dvec3& to, const GroundQuery& ground) {
  // Sweep the path so a fast plane cannot step over a ridge between two checks.
  // The aero model meets the ground with its wheels, the arcade one with its clearance.
  const bool wheels = params_.model == FlightPreset::Aero;
  const double bottom = wheels ? params_.gearHeight : params_.crashClearance;
  const glm::dvec3 from = state_.position;
  const double distance = glm::length(to - from);
  const int checks = std::max(1, static_cast<int>(std::ceil(distance / params_.sweepSpacing)));
  for (int i = 1; i <= checks; ++i) {
    const glm::dvec3 p = glm::mix(from, to, static_cast<double>(i) / checks);
    const double surface = surfaceHeight(ground, p.x, p.z);
    if (p.y < surface + bottom) {
      if (wheels && surface > kSeaLevel) {
        touchDown(p, surface);
      } else {
        crashAt(p, surface, surface > kSeaLevel ? CrashCause::Terrain : CrashCause::Sea);
      }
      return;
    }
    if (obstacles_.hit && p.y < surface + obstacles_.reach + params_.crashClearance &&
        obstacles_.hit(p, params_.crashClearance)) {
      crashAt(p, p.y, CrashCause::Tree);  // caught in the tree, where it hit
      return;
    }
  }
  state_.position = to;
}

void FlightModel::crashAt(glm::dvec3 contact, double surface, CrashCause cause) {
  state_.position = glm::dvec3(contact.x, surface, contact.z);
  state_.speed = 0.0;
  state_.velocity = glm::dvec3(0.0);
  state_.bodyRate = glm::dvec3(0.0);
  state_.throttle = 0.0;
  state_.boost = false;
  state_.crashed = true;
  state_.onGround = false;
  state_.timeSinceCrash = 0.0;
  state_.crashCause = cause;
}

void FlightModel::touchDown(const glm::dvec3& contact, double surface) {
  Touchdown t;
  t.sinkRate = std::max(-state_.velocity.y, 0.0);
  t.bank = std::abs(state_.roll());
  t.pitch = state_.pitch();
  t.speed = glm::length(state_.velocity);
  t.time = time_;
  RunwayContact runway;
  t.onRunway = runways_ && runways_(contact.x, contact.z, runway) && runway.paved;
  t.runway = runway.centre;
  t.centreline = runway.centreline;
  t.landed = t.onRunway && t.sinkRate <= params_.maxSinkRate && t.bank <= params_.maxTouchdownBank &&
             t.pitch >= params_.minTouchdownPitch && t.pitch <= params_.maxTouchdownPitch && t.speed <= params_.maxTouchdownSpeed;
  state_.touchdown = t;
  ++state_.touchdowns;
  if (!t.landed) {
    crashAt(contact, surface, t.onRunway ? CrashCause::Landing : CrashCause::Terrain);
    return;
  }
  ++state_.landings;
  state_.onGround = true;
  state_.position = glm::dvec3(contact.x, surface + params_.gearHeight, contact.z);
  // On the wheels: the wings level, the nose on the ground or above it, rolling along it.
  const double yaw = state_.yaw();
  state_.orientation = orientationFromAngles(yaw, std::clamp(state_.pitch(), 0.0, params_.maxGroundPitch), 0.0);
  state_.bodyRate = glm::dvec3(0.0);
  const glm::dvec3 heading(portable::cos(yaw), 0.0, portable::sin(yaw));
  state_.velocity = std::max(glm::dot(state_.velocity, heading), 0.0) * heading;
  state_.speed = glm::length(state_.velocity);
}

void FlightModel::rollSubstep(const FlightInput& input, double dt, const GroundQuery& ground) {
  // The air's forces as in flight, without the assist (which would pull the nose up to hold a
  // level path), then the wheels': no sinking, no sliding sideways, friction along the roll.
  const glm::dvec3 before = state_.velocity;
  const double pitchBefore = state_.pitch();
  aeroSubstep(state_, input, dt, params_.aero, params_.pitchRate, params_.rollRate, params_.yawRate, false);
  const double lifted = state_.velocity.y;  // what lift, thrust and weight did to a plane not sinking
  double yaw = state_.yaw();
  double along = glm::dot(state_.velocity, glm::dvec3(portable::cos(yaw), 0.0, portable::sin(yaw)));
  yaw += params_.steeringRate * input.yaw * std::clamp(std::abs(along) / 5.0, 0.0, 1.0) * dt;  // the nose wheel
  const glm::dvec3 heading(portable::cos(yaw), 0.0, portable::sin(yaw));
  const double friction = (params_.rollingFriction + (input.brakes ? params_.brakeFriction : 0.0)) * params_.aero.gravity * dt;
  along = along > 0.0 ? std::max(along - friction, 0.0) : std::min(along + friction, 0.0);
  // The stick back raises the nose as the air lets it; released, the nose settles onto its wheel.
  const double pitch = input.pitch > 0.0 ? state_.pitch() : pitchBefore - params_.noseSettleRate * dt;
  const double held = std::clamp(pitch, 0.0, params_.maxGroundPitch);
  state_.orientation = orientationFromAngles(yaw, held, 0.0);
  state_.bodyRate = glm::dvec3(0.0, 0.0, held == pitch ? state_.bodyRate.z : 0.0);
  state_.velocity = along * heading + glm::dvec3(0.0, std::max(lifted, 0.0), 0.0);
  state_.speed = glm::length(state_.velocity);
  state_.angleOfAttack = angleOfAttack(state_);
  // On its wheels the air over the wing is no warning (a weight-on-wheels switch silences the horn).
  state_.stalled = state_.stallWarning = false;
  const glm::dvec3 to = state_.position + (before + state_.velocity) * (0.5 * dt);
  if (lifted > 0.0) {
    state_.onGround = false;  // the lift carries it: flying again
    moveTo(to, ground);
    return;
  }
  const double surface = surfaceHeight(ground, to.x, to.z);
  if (surface <= kSeaLevel) {
    crashAt(to, kSeaLevel, CrashCause::Sea);
    return;
  }
  RunwayContact runway;
  if (!(runways_ && runways_(to.x, to.z, runway)) && std::abs(along) > params_.runwayExcursionSpeed) {
    crashAt(to, surface, CrashCause::Terrain);  // off the levelled ground at speed
    return;
  }
  state_.position = glm::dvec3(to.x, surface + params_.gearHeight, to.z);
  if (obstacles_.hit && obstacles_.hit(state_.position, params_.crashClearance)) crashAt(state_.position, surface, CrashCause::Tree);
}

void FlightModel::respawn(const GroundQuery& ground) {
  const double yaw = state_.yaw();
  const glm::dvec3 heading(portable::cos(yaw), 0.0, portable::sin(yaw));
  const glm::dvec3 here = state_.position;

  double highest = surfaceHeight(ground, here.x, here.z);
  const int samples = static_cast<int>(std::ceil(params_.respawnLookAhead / kRespawnSampleSpacing));
  for (int i = 1; i <= samples; ++i) {
    const glm::dvec3 p = here + heading * (params_.respawnLookAhead * i / samples);
    highest = std::max(highest, surfaceHeight(ground, p.x, p.z));
  }

  const int landings = state_.landings, touchdowns = state_.touchdowns;
  const Touchdown touchdown = state_.touchdown;
  state_ = FlightState{};
  state_.landings = landings;  // the flight's record goes on
  state_.touchdowns = touchdowns;
  state_.touchdown = touchdown;
  state_.position = glm::dvec3(here.x, highest + params_.respawnClearance, here.z);
  state_.orientation = orientationFromAngles(yaw, 0.0, 0.0);
  cruise();
}

}  // namespace sky
