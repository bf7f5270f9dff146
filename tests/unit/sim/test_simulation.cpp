// The simulation as the app drives it: keys from a person and a script, frame lengths, the
// frame clamp, script actions handed back to the app, repeatability.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "core/sim/simulation.h"

namespace sky {
namespace {

const GroundQuery kFlat = [](double, double) { return 10.0; };

Simulation flyingAt(double height) {
  Simulation sim(kFlat);
  sim.start({0.0, height, 0.0}, 0.0, false);
  return sim;
}

bool sameState(const FlightState& a, const FlightState& b) {
  return std::memcmp(&a.position, &b.position, sizeof a.position) == 0 &&
         std::memcmp(&a.orientation, &b.orientation, sizeof a.orientation) == 0 && a.speed == b.speed;
}

TEST(Simulation, AStateThatIsNotANumberStartsAgainAboveTheGround) {
  // Whatever made it (here a start at NaN metres), a state that is not finite never reaches the
  // camera or the terrain: the step puts the plane back above the ground and counts a repair.
  Simulation sim(kFlat);
  sim.start({0.0, std::nan(""), 0.0}, 0.0, false);
  sim.advance(0.5, false, {});
  EXPECT_TRUE(finite(sim.flight().state()));
  EXPECT_TRUE(finite(sim.shownState()));
  EXPECT_GT(sim.flight().state().position.y, 10.0);
  EXPECT_EQ(sim.repairs(), 1);
  sim.advance(0.5, false, {});
  EXPECT_EQ(sim.repairs(), 1) << "repaired once, then it flies";
  EXPECT_EQ(flyingAt(500.0).repairs(), 0);
}

TEST(Simulation, ARealFrameIsClampedAFixedOneIsSimulatedInFull) {
  Simulation real = flyingAt(500.0), fixed = flyingAt(500.0);
  real.advance(30.0, true, {});    // a pause in the debugger: 0.25 s, not 30 s
  fixed.advance(1.0, false, {});   // --dt 1: the whole second
  EXPECT_DOUBLE_EQ(real.time(), kMaxRealFrameSeconds);
  EXPECT_DOUBLE_EQ(fixed.time(), 1.0);
  const double cruise = FlightParams{}.cruiseSpeed;
  EXPECT_LE(real.flight().state().position.x, cruise * kMaxRealFrameSeconds + 1e-9);
  EXPECT_GT(fixed.flight().state().position.x, cruise * 0.9);
}

TEST(Simulation, NothingMovesWhilePaused) {
  Simulation sim = flyingAt(500.0);
  const FlightState before = sim.flight().state();
  sim.press(Key::W, InputSource::Person);
  sim.advance(0.0, true, {});
  EXPECT_TRUE(sameState(before, sim.flight().state()));
  EXPECT_EQ(sim.time(), 0.0);
}

TEST(Simulation, HeldThrottleSpeedsUpAndReleaseLetsDragWork) {
  Simulation sim = flyingAt(500.0);
  sim.press(Key::W, InputSource::Person);
  for (int i = 0; i < 120; ++i) sim.advance(1.0 / 60.0, true, {});
  const double fast = sim.flight().state().speed;
  EXPECT_GT(fast, FlightParams{}.cruiseSpeed + 10.0);
  sim.release(Key::W, InputSource::Person);
  for (int i = 0; i < 120; ++i) sim.advance(1.0 / 60.0, true, {});
  EXPECT_LT(sim.flight().state().speed, fast);
}

TEST(Simulation, FocusLossReleasesThePersonsKeysNotTheScripts) {
  // The same scripted boost, once with a person's key held and focus lost half-way: the
  // script's keys stay down, so both runs end bit for bit alike.
  const char* script = "0 press W\n0 press SHIFT\n5 release SHIFT\n";
  Simulation quiet = flyingAt(800.0), disturbed = flyingAt(800.0);
  ASSERT_EQ(quiet.playScript(script), "");
  ASSERT_EQ(disturbed.playScript(script), "");
  for (int frame = 0; frame < 120; ++frame) {
    quiet.advance(0.05, false, {});
    if (frame == 30) disturbed.press(Key::A, InputSource::Person);  // a person yaws left a moment,
    if (frame == 31) disturbed.releasePerson();                     // then another window takes focus
    disturbed.advance(0.05, false, {});
  }
  EXPECT_GT(quiet.flight().state().speed, 100.0);
  // The person's yaw turned it; the script's throttle and boost went on regardless.
  EXPECT_NE(quiet.flight().state().headingDegrees(), disturbed.flight().state().headingDegrees());
  EXPECT_NEAR(quiet.flight().state().speed, disturbed.flight().state().speed, 1e-6);
}

// A script's set lines reach the app when the simulated clock reaches them, in order, once.
TEST(Simulation, AScriptsSetLinesAreHandedOutAtTheirTime) {
  Simulation sim = flyingAt(800.0);
  ASSERT_EQ(sim.playScript("0.5 set seed 7\n0.5 set view 4096\n2 set air fog\n"), "");
  sim.advance(0.25, false, {});
  EXPECT_TRUE(sim.takeSettings().empty()) << "before its time";
  sim.advance(0.5, false, {});
  const std::vector<ScriptEvent> due = sim.takeSettings();
  ASSERT_EQ(due.size(), 2u);
  EXPECT_EQ(due[0].option, "seed");
  EXPECT_EQ(due[1].option, "view");
  EXPECT_TRUE(sim.takeSettings().empty()) << "handed out twice";
  sim.advance(2.0, false, {});
  const std::vector<ScriptEvent> last = sim.takeSettings();
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].text, "fog");
}

TEST(Simulation, APersonReleasesAKeyAScriptHoldsAndANewScriptStartsClean) {
  Simulation sim = flyingAt(800.0);
  ASSERT_EQ(sim.playScript("0 press W\n"), "");
  sim.advance(0.5, false, {});
  sim.release(Key::W, InputSource::Person);  // the person's W up: not stuck
  const double a = sim.flight().state().speed;
  sim.advance(0.5, false, {});
  EXPECT_LT(sim.flight().state().speed, a);
  ASSERT_EQ(sim.playScript("0 press SHIFT\n"), "");
  ASSERT_EQ(sim.playScript("0 axis yaw 0\n"), "");  // replaces it: SHIFT is let go
  sim.advance(0.5, false, {});
  EXPECT_FALSE(sim.flight().state().boost);
}

TEST(Simulation, AScriptedPauseStopsAtItsStep) {
  for (const double frame : {0.05, 1.0}) {
    Simulation sim = flyingAt(800.0);
    ASSERT_EQ(sim.playScript("0.5 press P\n"), "");
    for (int i = 0; i < static_cast<int>(2.0 / frame); ++i) sim.advance(frame, false, {});
    EXPECT_TRUE(sim.paused());
    EXPECT_NEAR(sim.time(), 0.5, 1e-9) << "frames of " << frame << " s";
  }
}

TEST(Simulation, ScriptsActAtTheirOwnTimesWhateverTheFrameLength) {
  const char* script = "0 press W\n0.5 axis roll 0.4\n1.3 axis roll 0\n2 release W\n";
  FlightState end[2];
  const double frames[2] = {1.0 / 120.0, 0.25};
  for (int r = 0; r < 2; ++r) {
    Simulation sim = flyingAt(800.0);
    ASSERT_EQ(sim.playScript(script), "");
    while (sim.time() < 3.0 - 1e-9) sim.advance(frames[r], false, {});
    end[r] = sim.flight().state();
  }
  EXPECT_TRUE(sameState(end[0], end[1]));
  EXPECT_NE(end[0].headingDegrees(), 0.0);  // the roll turned it
}

TEST(Simulation, ScriptedAppKeysComeBackAsActionsAndSimulationKeysAct) {
  Simulation sim = flyingAt(800.0);
  ASSERT_EQ(sim.playScript("0.2 press F12\n0.3 press C\n0.4 press F1\n"), "");
  std::vector<Action> actions;
  for (int i = 0; i < 10; ++i) {
    for (Action a : sim.advance(0.05, false, {})) actions.push_back(a);
  }
  EXPECT_EQ(actions, (std::vector<Action>{Action::Screenshot, Action::Help}));
  EXPECT_EQ(sim.chase().viewMode(), ViewMode::Cockpit);
  EXPECT_EQ(sim.press(Key::C, InputSource::Person), Action::None);
  EXPECT_EQ(sim.chase().viewMode(), ViewMode::Chase);
  EXPECT_EQ(sim.press(Key::Escape, InputSource::Person), Action::ReleaseMouse);
}

TEST(Simulation, RespawnLiftsThePlaneClearAndTheCameraFollowsAtOnce) {
  Simulation sim(kFlat);
  sim.start({0.0, 11.0, 0.0}, 0.0, false);  // just above the ground
  EXPECT_EQ(sim.press(Key::R, InputSource::Person), Action::None);
  const glm::dvec3 p = sim.flight().state().position;
  EXPECT_GE(p.y, 10.0 + FlightParams{}.respawnClearance - 1e-9);
  EXPECT_LT(glm::length(sim.chase().position() - p), 30.0);  // no swoop from the old spot
}

TEST(Simulation, AfterACrashAndRespawnTheHeldControlsActExactlyAsAtTheStart) {
  // W and full down stick held from a start exactly where a respawn puts the plane (its
  // clearance over flat ground, heading east): the dive after each respawn is the dive from the
  // start, step for step. (Once, after a respawn, the same stick took 15 s to pitch the nose
  // down as far as it had in 2 s.)
  Simulation sim(kFlat);
  sim.setFlightModel(FlightPreset::Aero, true);
  sim.start({0.0, 10.0 + FlightParams{}.respawnClearance, 0.0}, 0.0, false);
  ASSERT_EQ(sim.playScript("0.0 press W\n0.0 axis pitch -1.0\n"), "");
  // Pitch and height each step, from the start and from each respawn (its state, then each step).
  std::vector<std::vector<double>> dives{{sim.flight().state().pitch(), sim.flight().state().position.y}};
  bool wasCrashed = false;
  std::size_t crashes = 0;
  for (int step = 0; step < 120 * 20 && crashes < 3; ++step) {
    sim.advance(1.0 / 120.0, false, {});  // one fixed step each
    const FlightState& s = sim.flight().state();
    if (wasCrashed && !s.crashed) dives.emplace_back();
    crashes += s.crashed && !wasCrashed;
    wasCrashed = s.crashed;
    if (!s.crashed) {
      dives.back().push_back(s.pitch());
      dives.back().push_back(s.position.y);
    }
  }
  ASSERT_EQ(crashes, 3u) << "the dive did not crash three times in 20 s";
  ASSERT_GT(dives[0].size(), 2u * 120);  // over a second of diving
  EXPECT_LT(dives[0][2 * 120], -0.5) << "the nose is not down a second into the dive";
  for (int d = 1; d < 3; ++d) {
    for (std::size_t i = 0; i < std::min(dives[0].size(), dives[d].size()); ++i) {
      ASSERT_NEAR(dives[d][i], dives[0][i], 1e-9) << "dive " << d << ", step " << i / 2 << (i % 2 ? " height" : " pitch");
    }
    ASSERT_EQ(dives[d].size(), dives[0].size()) << "dive " << d << " lasted another number of steps";
  }
}

TEST(Simulation, AScriptThatFailsToParseChangesNothing) {
  Simulation sim = flyingAt(500.0);
  EXPECT_NE(sim.playScript("0 press W\nbogus\n").find("line 2"), std::string::npos);
  sim.advance(1.0, false, {});
  EXPECT_LT(sim.flight().state().speed, FlightParams{}.cruiseSpeed);  // no throttle: only drag
}

}  // namespace
}  // namespace sky
