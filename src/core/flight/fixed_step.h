// FixedStepper: runs the simulation at a fixed rate whatever the frame rate, so flight
// behaves the same at 30 and at 144 fps. Per frame:
//     for (int n = stepper.advance(frameDt); n > 0; --n) {
//         previous = model.state();
//         model.step(input, stepper.step(), ground);
//     }
//     draw(interpolate(previous, model.state(), stepper.alpha()));
#pragma once

#include <cmath>  // floor, isfinite

#include "core/flight/flight_model.h"  // FlightState, for interpolate()

namespace sky {

inline constexpr int kStepsPerSecond = 120;  // the simulation's fixed steps (a recording's clock)

class FixedStepper {
 public:
  // hz > 0: simulation steps per second. How long a frame may be is the caller's policy
  // (core/sim/simulation.h clamps real frames).
  explicit FixedStepper(double hz = kStepsPerSecond) : step_(1.0 / hz) {}

  // Adds one frame's time (negative or NaN counts as 0) and returns how many fixed steps to
  // run now.
  int advance(double frameDt) {
    if (!(frameDt > 0.0)) frameDt = 0.0;
    accumulator_ += frameDt;
    // The tiny bias counts a step that rounding left a hair short (3 x 1/360 s must be
    // exactly one 1/120 s step), so equal time gives equal step counts at any frame rate.
    const double steps = std::floor(accumulator_ / step_ + 1e-9);
    accumulator_ = steps * step_ < accumulator_ ? accumulator_ - steps * step_ : 0.0;
    return static_cast<int>(steps);
  }

  // How far the time left over is into the next step, [0, 1): blend the last two states.
  double alpha() const { return accumulator_ / step_; }

  double step() const { return step_; }  // seconds per fixed step

 private:
  double step_;
  double accumulator_ = 0.0;  // seconds not yet simulated
};

// The state to draw between two fixed steps: position lerp, orientation slerp; discrete
// fields (crashed, boost) come from `current`.
inline FlightState interpolate(const FlightState& previous, const FlightState& current,
                               double alpha) {
  FlightState blended = current;
  blended.position = glm::mix(previous.position, current.position, alpha);
  blended.orientation = glm::slerp(previous.orientation, current.orientation, alpha);
  blended.speed = glm::mix(previous.speed, current.speed, alpha);
  return blended;
}

}  // namespace sky
