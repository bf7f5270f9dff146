#include "core/flight/aerodynamics.h"

#include <algorithm>  // clamp, max, min
#include <cmath>      // sqrt

#include "core/flight/flight_model.h"  // FlightInput, FlightState
#include "core/math/portable.h"        // the same bits on every target (flight_model.cpp)

namespace sky {

namespace {

constexpr double kAssistDeadZone = 0.02;  // a roll or pitch input smaller than this counts as released
constexpr double kPathReturn = 0.3;       // 1/s: how fast the assist steers back to the held climb angle

// v with its component along the unit vector `along` removed, made unit (zero if nothing is left).
glm::dvec3 perpendicular(const glm::dvec3& v, const glm::dvec3& along) {
  const glm::dvec3 p = v - along * glm::dot(v, along);
  const double n = glm::length(p);
  return n > 1e-9 ? p / n : glm::dvec3(0.0);
}

// The airflow in body axes (x nose, y top, z right wing).
glm::dvec3 bodyVelocity(const FlightState& s) { return glm::conjugate(s.orientation) * s.velocity; }

double dynamicPressure(const AeroParams& p, double altitude, double speed) {
  return 0.5 * airDensity(p, altitude) * speed * speed;
}

double referencePressure(const AeroParams& p) { return 0.5 * p.seaLevelDensity * p.referenceSpeed * p.referenceSpeed; }

}  // namespace

double airDensity(const AeroParams& p, double altitude) {
  return p.seaLevelDensity * portable::exp(-std::max(altitude, 0.0) / p.densityScaleHeight);
}

double liftCoefficient(const AeroParams& p, double alpha) {
  const auto linear = [&](double a) { return p.liftAtZero + p.liftSlope * a; };
  const auto fallen = [&](double peak, double past) {  // towards stallLift * peak over stallWidth
    const double t = std::min(past / p.stallWidth, 1.0);
    return peak * (1.0 - (1.0 - p.stallLift) * t * (2.0 - t));
  };
  if (alpha > p.stallAngle) return fallen(linear(p.stallAngle), alpha - p.stallAngle);
  if (alpha < p.negativeStallAngle) return fallen(linear(p.negativeStallAngle), p.negativeStallAngle - alpha);
  return linear(alpha);
}

double angleOfAttack(const FlightState& s) {
  const glm::dvec3 b = bodyVelocity(s);
  return b.x * b.x + b.y * b.y > 1e-12 ? portable::atan2(-b.y, b.x) : 0.0;
}

double sideslip(const FlightState& s) {
  const glm::dvec3 b = bodyVelocity(s);
  const double along = std::sqrt(b.x * b.x + b.y * b.y);
  return along > 1e-6 || b.z != 0.0 ? portable::atan2(b.z, along) : 0.0;
}

LevelTrim levelFlightTrim(const AeroParams& p, double speed, double altitude) {
  // Vertical: L + T sin(alpha) = W; along the flight path: T cos(alpha) = D(CL). A few rounds
  // of fixed-point iteration converge (the thrust's share is a few per cent of the weight).
  const double qs = dynamicPressure(p, altitude, std::max(speed, 1.0)) * p.wingArea;
  const double weight = p.mass * p.gravity;
  LevelTrim t;
  double thrust = 0.0;
  // In air too thin to hold the plane up (tens of km high) no angle short of the stall does:
  // the trim stops at the stall, and the plane sinks until the air carries it.
  for (int i = 0; i < 8; ++i) {
    const double cl = std::min((weight - thrust * portable::sin(t.alpha)) / qs, liftCoefficient(p, p.stallAngle));
    t.alpha = std::clamp((cl - p.liftAtZero) / p.liftSlope, p.negativeStallAngle, p.stallAngle);
    thrust = qs * (p.parasiticDrag + p.inducedDrag * cl * cl) / portable::cos(t.alpha);
  }
  t.lever = std::clamp(thrust / p.maxThrust, 0.0, 1.0);
  return t;
}

glm::dvec3 aeroSubstep(FlightState& s, const FlightInput& input, double dt, const AeroParams& p, double pitchRate,
                       double rollRate, double yawRate, bool levelAssist) {
  // The lever stays where W and S (or a slider) leave it; S with the lever closed is the air brake.
  s.lever = input.lever >= 0.0 ? std::min(input.lever, 1.0)
                               : std::clamp(s.lever + input.throttle * p.throttleRate * dt, 0.0, 1.0);
  const bool airBrake = input.throttle < 0.0 && s.lever == 0.0 && !input.boost;
  s.boost = input.boost;
  s.throttle = input.boost ? 1.0 : airBrake ? -1.0 : s.lever;
  const double thrust = p.maxThrust * (input.boost ? 2.0 : s.lever);

  // Forces, with the state at the start of the step.
  const glm::dvec3 front = s.front(), up = s.up(), right = s.right();
  const double speed = glm::length(s.velocity);
  const double alpha = angleOfAttack(s), beta = sideslip(s);
  const double q = dynamicPressure(p, s.position.y, speed);
  const double cl = liftCoefficient(p, alpha);
  const double past = std::max({alpha - p.stallAngle, p.negativeStallAngle - alpha, 0.0});
  const double cd = p.parasiticDrag + p.inducedDrag * cl * cl + p.stallDrag * past * past + (airBrake ? p.airBrakeDrag : 0.0);
  glm::dvec3 force = thrust * front + glm::dvec3(0.0, -p.mass * p.gravity, 0.0);
  if (speed > 1e-6) {
    const glm::dvec3 flow = s.velocity / speed;
    const double qs = q * p.wingArea;
    force += qs * cl * perpendicular(up, flow) - qs * cd * flow - qs * p.sideForce * beta * perpendicular(right, flow);
  }
  const glm::dvec3 before = s.velocity;
  s.velocity += force / p.mass * dt;

  // Attitude: the stick commands body rates, as strong as the airflow over the controls lets
  // it; weathercock stability turns the nose into the airflow (towards the trimmed angle of
  // attack, that of level flight at the reference speed); the level assist rolls the wings
  // level once the roll input is released.
  const double pressure = q / referencePressure(p);
  const double authority = std::clamp(pressure, p.minAuthority, 1.0);
  const double stability = std::clamp(pressure, 0.5, 1.5);
  double roll = rollRate * input.roll * authority;
  // The leveller rests while the nose points nearly straight up or down (the bank means little
  // there) and while a pull holds the plane over the top of a loop; never faster than the stick.
  const bool overTheTop = s.up().y < 0.0 && std::abs(input.pitch) >= kAssistDeadZone;
  if (levelAssist && std::abs(input.roll) < kAssistDeadZone && std::abs(front.y) < 0.9 && !overTheTop) {
    roll = std::clamp(-p.levelAssistRate * s.roll(), -rollRate, rollRate);
  }
  // The angle of attack the nose is pulled to: the trim's; with the assist and the pitch input
  // released, the one whose lift holds the flight path where it points (no phugoid: more thrust
  // then means more speed, not a climb), and in a bank the lift's vertical share (making up for
  // up to 60 degrees of it; held up to about 78, beyond that, or inverted, the trim again).
  // Either way short of the stall (the trim's angle grows with altitude as the air thins).
  double pull = std::min(levelFlightTrim(p, p.referenceSpeed, s.position.y).alpha, p.stallAngle - p.stallWarningMargin);
  const double bankCosine = s.up().y / std::max(std::sqrt(1.0 - front.y * front.y), 1e-6);  // cos(roll)
  const double path = speed > 1e-6 ? portable::asin(std::clamp(before.y / speed, -1.0, 1.0)) : 0.0;  // climb angle
  const bool holding = levelAssist && std::abs(input.pitch) < kAssistDeadZone && speed > 1.0 && bankCosine > 0.2;
  if (!holding) s.heldPath = path;  // the path to hold is the one the stick left
  if (holding) {
    // Lift for the path's share of the weight, less the thrust's, plus what turns the path back
    // to the held one at kPathReturn per second per radian.
    const double lift = p.mass * p.gravity * portable::cos(path) - thrust * portable::sin(alpha) +
                        p.mass * speed * kPathReturn * (s.heldPath - path);
    const double needed = lift / (q * p.wingArea * std::max(bankCosine, 0.5));
    pull = std::clamp((needed - p.liftAtZero) / p.liftSlope, p.negativeStallAngle + p.stallWarningMargin,
                      p.stallAngle - p.stallWarningMargin);
  }
  const double pitch = pitchRate * input.pitch * authority - p.pitchStability * stability * (alpha - pull);
  const double yaw = yawRate * input.yaw * authority + p.yawStability * stability * beta;  // right is positive
  const glm::dvec3 target(roll, -yaw, pitch);  // about nose, top, right wing
  s.bodyRate += (target - s.bodyRate) * (1.0 - portable::exp(-dt / p.rateResponse));
  const double rate = glm::length(s.bodyRate);
  if (rate > 0.0) s.orientation = glm::normalize(s.orientation * portable::angleAxis(rate * dt, s.bodyRate / rate));

  s.speed = glm::length(s.velocity);
  s.angleOfAttack = angleOfAttack(s);
  s.stalled = s.angleOfAttack > p.stallAngle || s.angleOfAttack < p.negativeStallAngle;
  s.stallWarning = s.stalled || s.angleOfAttack > p.stallAngle - p.stallWarningMargin;
  return (before + s.velocity) * (0.5 * dt);
}

}  // namespace sky
