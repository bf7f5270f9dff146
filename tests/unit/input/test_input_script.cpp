#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/input/input_script.h"

namespace sky {
namespace {

TEST(InputScript, ParsesEveryKindWithCommentsAndBlankLines) {
  const char* text =
      "# take off, bank right, boost\n"
      "\n"
      "0 press W\n"
      "0.5   axis  Roll 0.75   # trailing comment\r\n"
      "0.5 press shift\n"
      "\t2 release w\n"
      "2.25 AXIS throttle -1\n"
      "3 press F12\n"
      "3 release SHIFT";  // no final newline
  const ScriptParseResult result = parseInputScript(text);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.errorLine, 0);
  ASSERT_EQ(result.events.size(), 7u);

  EXPECT_EQ(result.events[0].kind, ScriptEvent::Press);
  EXPECT_EQ(result.events[0].key, Key::W);
  EXPECT_EQ(result.events[0].time, 0.0);

  EXPECT_EQ(result.events[1].kind, ScriptEvent::Axis);
  EXPECT_EQ(result.events[1].axis, ScriptAxis::Roll);
  EXPECT_DOUBLE_EQ(result.events[1].value, 0.75);
  EXPECT_DOUBLE_EQ(result.events[1].time, 0.5);

  EXPECT_EQ(result.events[2].key, Key::Shift);
  EXPECT_EQ(result.events[3].kind, ScriptEvent::Release);
  EXPECT_EQ(result.events[3].key, Key::W);
  EXPECT_DOUBLE_EQ(result.events[4].value, -1.0);
  EXPECT_EQ(result.events[5].key, Key::F12);
  EXPECT_DOUBLE_EQ(result.events[6].time, 3.0);
}

// `set` takes a settings panel's option as its flag would, and only those: not the files, not
// the run's length.
TEST(InputScript, SetTakesAPanelsOptionAsItsFlag) {
  const ScriptParseResult r = parseInputScript("0 set seed 7\n2.5 SET View 4096\n3 set air fog\n");
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.events.size(), 3u);
  EXPECT_EQ(r.events[0].kind, ScriptEvent::Set);
  EXPECT_EQ(r.events[0].option, "seed");
  EXPECT_EQ(r.events[0].text, "7");
  EXPECT_EQ(r.events[1].option, "view");
  EXPECT_DOUBLE_EQ(r.events[1].time, 2.5);
  for (const char* bad : {"0 set frames 10\n", "0 set screenshot x.png\n", "0 set pos 0,100,0\n"}) {
    const ScriptParseResult b = parseInputScript(bad);
    EXPECT_FALSE(b.ok()) << bad;
    EXPECT_NE(b.error.find("unknown setting"), std::string::npos) << b.error;
  }
}

TEST(InputScript, EmptyScriptIsValid) {
  EXPECT_TRUE(parseInputScript("").ok());
  const ScriptParseResult onlyComments = parseInputScript("# nothing\n\n   \n");
  EXPECT_TRUE(onlyComments.ok());
  EXPECT_TRUE(onlyComments.events.empty());
}

struct BadLine {
  std::string text;
  int line;
  std::string message;
};

TEST(InputScript, ReportsEachErrorWithItsLine) {
  const BadLine cases[] = {
      {"0 press W\n1 press Q\n2 press X1\n", 3, "line 3: unknown key 'X1'"},
      {"abc press W\n", 1, "line 1: bad time 'abc' (expected seconds >= 0)"},
      {"# c\n-1 press W\n", 2, "line 2: bad time '-1' (expected seconds >= 0)"},
      {"1.5x press W\n", 1, "line 1: bad time '1.5x' (expected seconds >= 0)"},
      {"2 press W\n1.5 release W\n", 2, "line 2: time 1.5 is earlier than the line before (2)"},
      {"1\n", 1, "line 1: missing command after the time"},
      {"1 hold W\n", 1, "line 1: unknown command 'hold' (expected press, release, axis or set)"},
      {"1 set seed\n", 1, "line 1: 'set' needs an option and a value"},
      {"1 set seed -3\n", 1, "line 1: invalid value '-3' for --seed (expected an integer 0..4294967295)"},
      {"1 set air smog\n", 1, "line 1: invalid value 'smog' for --air (expected scattering or fog)"},
      {"1 set view 30000 now\n", 1, "line 1: unexpected 'now' at the end of the line"},
      {"\n\n1 release\n", 3, "line 3: 'release' needs a key"},
      {"1 press F13\n", 1, "line 1: unknown key 'F13'"},
      {"1 axis roll\n", 1, "line 1: 'axis' needs a name and a value"},
      {"1 axis flaps 0.5\n", 1,
       "line 1: unknown axis 'flaps' (expected pitch, roll, yaw or throttle)"},
      {"1 axis yaw left\n", 1, "line 1: bad axis value 'left'"},
      {"1 axis pitch 1.5\n", 1, "line 1: axis value 1.5 is outside [-1, 1]"},
      {"1 axis pitch -1.0000001\n", 1, "line 1: axis value -1.0000001 is outside [-1, 1]"},
      {std::string("0 press W\0junk\n", 15), 1, "line 1: unknown key 'W\\x00junk'"},  // the NUL said, not printed
      {"1 axis pitch nan\n", 1, "line 1: bad axis value 'nan'"},
      {"1 press W now\n", 1, "line 1: unexpected 'now' at the end of the line"},
      {"1 axis yaw 0.5 0.6\n", 1, "line 1: unexpected '0.6' at the end of the line"},
  };
  for (const BadLine& bad : cases) {
    const ScriptParseResult result = parseInputScript(bad.text);
    EXPECT_FALSE(result.ok()) << bad.text;
    EXPECT_EQ(result.errorLine, bad.line) << bad.text;
    EXPECT_EQ(result.error, bad.message) << bad.text;
    EXPECT_TRUE(result.events.empty()) << bad.text;
  }
}

TEST(ScriptPlayer, DeliversDueEventsOnceAndInOrder) {
  const ScriptParseResult script = parseInputScript(
      "0 press W\n"
      "1 press D\n"
      "1 axis roll 0.5\n"
      "2.5 release W\n");
  ASSERT_TRUE(script.ok()) << script.error;
  ScriptPlayer player(script.events);
  std::vector<std::string> seen;
  const auto record = [&seen](const ScriptEvent& e) {
    seen.push_back(e.kind == ScriptEvent::Axis ? "axis" : std::string(keyLabel(e.key)));
  };

  player.advanceTo(0.0, record);
  EXPECT_EQ(seen, (std::vector<std::string>{"W"}));
  player.advanceTo(0.5, record);
  EXPECT_EQ(seen.size(), 1u);
  player.advanceTo(1.0, record);  // same time: file order
  EXPECT_EQ(seen, (std::vector<std::string>{"W", "D", "axis"}));
  player.advanceTo(0.2, record);  // time going back delivers nothing again
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_FALSE(player.finished());
  player.advanceTo(100.0, record);
  EXPECT_EQ(seen, (std::vector<std::string>{"W", "D", "axis", "W"}));
  EXPECT_TRUE(player.finished());
}

TEST(ScriptPlayer, SortsEventsBuiltInCode) {
  std::vector<ScriptEvent> events(3);
  events[0] = {2.0, ScriptEvent::Release, Key::A, ScriptAxis::Pitch, 0.0};
  events[1] = {1.0, ScriptEvent::Press, Key::A, ScriptAxis::Pitch, 0.0};
  events[2] = {1.0, ScriptEvent::Axis, Key::Unknown, ScriptAxis::Yaw, -0.5};
  ScriptPlayer player(events);
  std::vector<double> times;
  std::vector<ScriptEvent::Kind> kinds;
  player.advanceTo(5.0, [&](const ScriptEvent& e) {
    times.push_back(e.time);
    kinds.push_back(e.kind);
  });
  EXPECT_EQ(times, (std::vector<double>{1.0, 1.0, 2.0}));
  EXPECT_EQ(kinds, (std::vector<ScriptEvent::Kind>{ScriptEvent::Press, ScriptEvent::Axis,
                                                   ScriptEvent::Release}));
}

}  // namespace
}  // namespace sky
