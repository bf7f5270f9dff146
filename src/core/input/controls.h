// Turns held keys, mouse motion, a gamepad and scripted axes into FlightInput. Keys are held
// per source: losing focus releases what a person holds, never what a script holds, so a
// scripted run is the same whatever the windows around it do. Mouse motion is an angle
// (radians per pixel) that waits until the fixed steps have turned the plane by it, at most at
// the full rate: the same motion steers the same at any frame rate.
#pragma once

#include <array>

#include <glm/vec2.hpp>

#include "core/flight/flight_model.h"
#include "core/input/bindings.h"
#include "core/input/gamepad.h"
#include "core/input/keys.h"

namespace sky {

enum class InputSource { Person, Script };

class Controls {
 public:
  void setKey(Key key, bool down, InputSource source) { held(source)[static_cast<int>(key)] = down; }
  // A person letting go of a key releases it whoever pressed it: nothing stays stuck.
  void releaseByPerson(Key key) {
    person_[static_cast<int>(key)] = false;
    script_[static_cast<int>(key)] = false;
  }
  void releaseScript() { script_.fill(false); }  // a new script starts with nothing held
  // Focus lost or page hidden: the person's keys and pending mouse motion go; a script's stay.
  void releasePerson() {
    held(InputSource::Person).fill(false);
    pendingMouse_ = glm::dvec2(0.0);
  }
  bool isDown(Action action) const;  // a key bound to it is held by any source

  // Keys, gamepad and scripted axes (clamped to [-1, 1]).
  FlightInput combine(const GamepadState& pad, const FlightInput& scripted) const;
  // The pitch keys' sense: false (the default) as a flight simulator's stick (Up, forward, lowers
  // the nose); true the other way, as --invert-pitch turns the mouse.
  void setInvertPitch(bool invert) { invertPitch_ = invert; }
  // Mouse motion (pixels, while captured) to be turned; sensitivity in radians per pixel,
  // invertPitch: mouse forward raises the nose.
  void addMouse(const glm::dvec2& pixels, double radiansPerPixel, bool invertPitch, const FlightParams& params);
  // `base` plus the part of the pending mouse angle that one fixed step of `step` s can turn.
  FlightInput forStep(const FlightInput& base, double step, const FlightParams& params);

 private:
  using KeySet = std::array<bool, kKeyCount>;
  KeySet& held(InputSource s) { return s == InputSource::Person ? person_ : script_; }
  KeySet person_{}, script_{};
  glm::dvec2 pendingMouse_{0.0};  // radians of pitch (x) and roll (y) still to turn
  bool invertPitch_ = false;
};

}  // namespace sky
