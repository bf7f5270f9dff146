// The key bindings: one table for the controls, the app and the help overlay.
#include <gtest/gtest.h>

#include "core/input/bindings.h"
#include "core/input/controls.h"

namespace sky {
namespace {

TEST(Bindings, EveryBoundKeyIsInTheHelp) {
  std::string help;
  for (const HelpRow& row : controlsHelp()) help += row.keys + " | " + row.does + "\n";
  for (int k = 1; k < kKeyCount; ++k) {
    const Key key = static_cast<Key>(k);
    if (actionFor(key) == Action::None) continue;
    EXPECT_NE(help.find(std::string(keyLabel(key))), std::string::npos) << keyLabel(key) << " missing from\n" << help;
  }
  EXPECT_NE(help.find("Q / E, Left / Right | roll"), std::string::npos) << help;
  EXPECT_NE(help.find("W / S | thrust"), std::string::npos) << help;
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
