// The key bindings: one table for the controls, the app and the help overlay.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "core/input/bindings.h"
#include "core/input/controls.h"
#include "core/input/gamepad.h"

namespace sky {
namespace {

// The key labels of a help row's keys column ("Mouse X, Q / E, Left / Right": Q, E, Left, Right).
std::set<std::string> keyTokens(const std::string& keys) {
  std::set<std::string> out;
  std::string token;
  for (std::size_t i = 0; i <= keys.size(); ++i) {
    const bool separator = i == keys.size() || keys[i] == ',' || keys[i] == '/';
    if (!separator) {
      token += keys[i];
      continue;
    }
    const std::size_t a = token.find_first_not_of(' '), b = token.find_last_not_of(' ');
    if (a != std::string::npos) out.insert(token.substr(a, b - a + 1));
    token.clear();
  }
  return out;
}

TEST(Bindings, EveryBoundKeyIsInTheHelp) {
  std::string help;
  std::set<std::string> listed;
  for (const HelpRow& row : controlsHelp()) {
    help += row.keys + " | " + row.does + "\n";
    for (const std::string& k : keyTokens(row.keys)) listed.insert(k);
  }
  for (int k = 1; k < kKeyCount; ++k) {
    const Key key = static_cast<Key>(k);
    if (actionFor(key) == Action::None) continue;
    EXPECT_EQ(listed.count(std::string(keyLabel(key))), 1u) << keyLabel(key) << " missing from\n" << help;
  }
  EXPECT_NE(help.find("Q / E, Left / Right | roll"), std::string::npos) << help;
  EXPECT_NE(help.find("W / S | throttle"), std::string::npos) << help;
}

TEST(Bindings, TheArrowsAreAStickUpPushesTheNoseDown) {
  EXPECT_EQ(actionFor(Key::Up), Action::PitchDown);
  EXPECT_EQ(actionFor(Key::Down), Action::PitchUp);
  Controls c;
  c.setKey(Key::Up, true, InputSource::Person);
  EXPECT_EQ(c.combine({}, {}).pitch, -1.0);
  c.setInvertPitch(true);  // --invert-pitch turns the keys as it turns the mouse
  EXPECT_EQ(c.combine({}, {}).pitch, 1.0);
  c.setKey(Key::Up, false, InputSource::Person);
  c.setKey(Key::Down, true, InputSource::Person);
  EXPECT_EQ(c.combine({}, {}).pitch, -1.0);
  bool listed = false;
  for (const HelpRow& row : controlsHelp()) listed |= row.keys == "Mouse Y, Down / Up" && row.does.find("Up pushes") != std::string::npos;
  EXPECT_TRUE(listed);
}

TEST(Bindings, ControlsSteerByTheTable) {
  Controls c;
  c.setKey(Key::Right, true, InputSource::Person);
  c.setKey(Key::W, true, InputSource::Script);
  c.setKey(Key::Shift, true, InputSource::Script);
  FlightInput in = c.combine({}, {});
  EXPECT_EQ(in.roll, 1.0);
  EXPECT_EQ(in.throttle, 1.0);
  EXPECT_TRUE(in.boost);
  c.setKey(Key::Q, true, InputSource::Person);  // left and right at once cancel
  EXPECT_EQ(c.combine({}, {}).roll, 0.0);
  c.releasePerson();
  in = c.combine({}, {});
  EXPECT_EQ(in.roll, 0.0);
  EXPECT_EQ(in.throttle, 1.0) << "a script's key was released by focus loss";
  EXPECT_LT(in.lever, 0.0) << "no slider: the keys move the lever";
}

// The page's throttle slider is a lever position (for aero) besides a trigger (for classic).
// The touch stick's response: a resting thumb commands nothing, a modest drag a modest share
// (the phone's repro, 40 x 30 px of a 68 px reach, had been 0.59 of full roll), the rim all of
// it, the direction kept, and more travel always more command.
TEST(Bindings, TheTouchStickIsDeadZonedAndGentleNearTheCentre) {
  const auto shaped = [](float x, float y) {
    stickResponse(x, y);
    return std::pair{x, y};
  };
  EXPECT_EQ(shaped(0.06f, -0.05f), (std::pair{0.0f, 0.0f})) << "a resting thumb steers";
  const auto [rx, ry] = shaped(-40.0f / 68.0f, -30.0f / 68.0f);
  EXPECT_LT(std::abs(rx), 0.4f) << "a modest drag is most of the roll";
  EXPECT_GT(std::abs(rx), 0.2f) << "a modest drag does too little";
  EXPECT_NEAR(ry / rx, 30.0f / 40.0f, 1e-5f) << "the direction changed";
  const auto [fx, fy] = shaped(0.0f, 1.0f);
  EXPECT_FLOAT_EQ(fy, 1.0f) << "the rim is not full";
  EXPECT_EQ(fx, 0.0f);
  float last = 0.0f;
  for (int i = 0; i <= 100; ++i) {
    const float v = shaped(i / 100.0f, 0.0f).first;
    EXPECT_GE(v, last) << "at " << i / 100.0;
    last = v;
  }
  EXPECT_EQ(shaped(NAN, 0.0f), (std::pair{0.0f, 0.0f}));
}

TEST(Bindings, ASliderPutsTheLeverWhereItIs) {
  Controls c;
  GamepadState slider;
  slider.connected = true;
  slider.rightTrigger = 0.3f;
  slider.lever = 0.3f;
  const FlightInput in = c.combine(slider, {});
  EXPECT_NEAR(in.lever, 0.3, 1e-6);
  EXPECT_NEAR(in.throttle, 0.3, 1e-6);
  slider.lever = 7.0f;
  EXPECT_EQ(c.combine(slider, {}).lever, 1.0);
}

TEST(Bindings, OnlySteeringIsHeld) {
  EXPECT_TRUE(isHeld(actionFor(Key::W)));
  EXPECT_TRUE(isHeld(actionFor(Key::Shift)));
  EXPECT_FALSE(isHeld(actionFor(Key::P)));
  EXPECT_FALSE(isHeld(actionFor(Key::R)));
  EXPECT_EQ(actionFor(Key::Space), Action::None);
}

}  // namespace
}  // namespace sky
