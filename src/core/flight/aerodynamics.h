// The `aero` flight model (--flight aero): a rigid plane in air under gravity. The forces:
//   lift    q S CL(alpha) at right angles to the airflow, in the plane of the airflow and the
//           wings' up; CL grows linearly with the angle of attack up to the stall, then falls
//           (a stall is recoverable: lower the nose, the air flows again);
//   drag    q S (CD0 + k CL^2) against the airflow (parasitic and induced), more in a stall
//           and with the air brake out;
//   thrust  along the nose, from a throttle lever that W / S move and that stays where it is
//           left (Shift, boost: twice the full thrust, whatever the lever);
//   weight  m g, down;
//   side    q S CY beta against sideslip, so the flight path follows the nose.
// q = rho v^2 / 2 with the air's density falling with altitude. The stick commands body rates
// (as the arcade model's), scaled by how much air flows over the controls; weathercock
// stability turns the nose towards the airflow at the angle of attack that flies level at the
// reference speed (the trim: hands off, it cruises there), which is what drops the nose in a
// stall. With
// the assist, a released roll input rolls the wings back to level within a few seconds, and a
// released pitch input holds the flight path where it points (the nose pulled to the angle of
// attack that keeps it, short of the stall).
// Units: SI (metres, seconds, kilograms, newtons, radians).
#pragma once

#include <glm/glm.hpp>

namespace sky {

struct FlightInput;
struct FlightState;

struct AeroParams {
  double mass = 1200.0;              // kg
  double wingArea = 16.0;            // m^2
  double seaLevelDensity = 1.225;    // kg/m^3
  double densityScaleHeight = 8500;  // m: the air is e times thinner 8.5 km up
  double gravity = 9.81;             // m/s^2

  double liftAtZero = 0.25;          // CL at zero angle of attack (a cambered wing)
  double liftSlope = 5.0;            // dCL/dalpha, per radian
  double stallAngle = glm::radians(15.0);          // the wing stalls above this angle of attack
  double negativeStallAngle = glm::radians(-12.0);  // and below this one
  double stallLift = 0.55;           // CL in a deep stall, as a share of the stall's CL
  double stallWidth = glm::radians(10.0);  // the lift falls to stallLift over this much more angle
  double parasiticDrag = 0.025;      // CD0
  double inducedDrag = 0.045;        // k in k CL^2
  double stallDrag = 1.2;            // extra CD per radian^2 past the stall
  double airBrakeDrag = 0.08;        // extra CD with the air brake out
  double sideForce = 1.0;            // CY per radian of sideslip

  double maxThrust = 3600.0;         // N at full throttle (about 120 m/s level; boost doubles it)
  double throttleRate = 0.5;         // lever travel per second with W or S held
  double referenceSpeed = 50.0;      // m/s at which the controls have their full authority
  double minAuthority = 0.15;        // what is left of it with almost no airflow
  double pitchStability = 2.5;       // 1/s: nose rate towards the airflow per radian of alpha
  double yawStability = 2.0;         // 1/s: the same for sideslip
  double rateResponse = 0.15;        // s: body rates follow the stick with this time constant
  double levelAssistRate = 1.2;      // 1/s: roll rate per radian of bank with the assist
  double stallWarningMargin = glm::radians(3.0);  // the HUD warns this far below the stall
};

// Air density at a height above sea level.
double airDensity(const AeroParams& p, double altitude);
// CL at an angle of attack: linear up to either stall angle, then falling towards stallLift
// times the stall's CL.
double liftCoefficient(const AeroParams& p, double alpha);
// Angle of attack and sideslip (radians) of a state: the airflow's angle to the nose in the
// plane of nose and top (positive: the nose above the flight path), and towards the right wing.
double angleOfAttack(const FlightState& s);
double sideslip(const FlightState& s);
// Level, unaccelerated flight at `speed` (true airspeed) and `altitude`: the angle of attack
// whose lift, with the thrust's share, holds the weight, and the lever (0..1) whose thrust
// along the nose balances the drag.
struct LevelTrim {
  double alpha = 0.0;
  double lever = 0.0;
};
LevelTrim levelFlightTrim(const AeroParams& p, double speed, double altitude);

// Advances the attitude, the body rates, the lever and the velocity of `s` by dt (up to 1/60 s;
// FlightModel splits longer steps) and returns the displacement over the step (the mean of the
// velocities before and after times dt). `pitchRate`, `rollRate`, `yawRate`: the stick's full
// rates in rad/s. Position and collision are the caller's.
glm::dvec3 aeroSubstep(FlightState& s, const FlightInput& input, double dt, const AeroParams& p, double pitchRate,
                       double rollRate, double yawRate, bool levelAssist);

}  // namespace sky
