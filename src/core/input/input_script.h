// InputScript: timed inputs read from text, to fly the app without a person (demos,
// screenshots, tests). One event per line:
//     TIME press KEY          e.g.  0.5 press W
//     TIME release KEY              3   release w
//     TIME axis NAME VALUE          1.2 axis roll -0.5
//     TIME set OPTION VALUE         20  set seed 7   (a settings panel's option, as its flag takes it)
// TIME is in seconds, >= 0, never smaller than the line before. Words are case-insensitive;
// KEY is a key name of core/input/keys.h (W A S D Q E R C P H M B N SHIFT SPACE UP DOWN LEFT RIGHT
// ESCAPE F1 F11 F12; what each does is core/input/bindings.cpp); NAME is pitch, roll, yaw or throttle and VALUE is in [-1, 1].
// '#' starts a comment.
#pragma once

#include <cstddef>  // size_t
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/input/keys.h"

namespace sky {

enum class ScriptAxis { Pitch, Roll, Yaw, Throttle };

struct ScriptEvent {
  enum Kind { Press, Release, Axis, Set };
  double time = 0.0;  // seconds from the start of the script
  Kind kind = Press;
  Key key = Key::Unknown;             // Press and Release
  ScriptAxis axis = ScriptAxis::Pitch;  // Axis
  double value = 0.0;                 // Axis: in [-1, 1]
  std::string option, text;           // Set: the option's name and its value, as the flag takes it
};

struct ScriptParseResult {
  std::vector<ScriptEvent> events;  // empty unless ok()
  std::string error;                // e.g. "line 3: unknown key 'X1'"
  int errorLine = 0;                // 1-based; 0 when ok()
  bool ok() const { return error.empty(); }
};

// Stops at the first bad line.
ScriptParseResult parseInputScript(std::string_view text);

// Hands out a script's events as the clock reaches them, each exactly once, in time order
// (events at the same time in the order they were given).
class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::vector<ScriptEvent> events);

  // Delivers every not yet delivered event with time <= `time` (seconds).
  void advanceTo(double time, const std::function<void(const ScriptEvent&)>& deliver);

  bool finished() const { return next_ == events_.size(); }

 private:
  std::vector<ScriptEvent> events_;
  std::size_t next_ = 0;
};

}  // namespace sky
