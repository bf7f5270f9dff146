#include "core/input/input_script.h"

#include "core/config/settings.h"
#include "core/input/keys.h"
#include "core/io/number_text.h"
#include "core/io/quote.h"

#include <algorithm>  // stable_sort
#include <cctype>     // toupper, tolower, isspace
#include <cmath>      // isfinite
#include <iterator>   // begin, end
#include <utility>    // move

namespace sky {

namespace {

std::string upper(std::string_view word) {
  std::string out(word);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string lower(std::string_view word) {
  std::string out(word);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool axisFromName(const std::string& name, ScriptAxis& axis) {
  static const std::pair<const char*, ScriptAxis> kAxes[] = {
      {"pitch", ScriptAxis::Pitch}, {"roll", ScriptAxis::Roll}, {"yaw", ScriptAxis::Yaw}, {"throttle", ScriptAxis::Throttle}};
  for (const auto& [n, a] : kAxes) {
    if (name == n) return axis = a, true;
  }
  return false;
}


std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::string quoted(std::string_view word) { return quote(word); }

// Parses one line's words into `event`; returns an error message, empty on success.
std::string parseEvent(const std::vector<std::string_view>& words, double previousTime,
                       ScriptEvent& event) {
  if (!parseNumber(words[0], event.time) || event.time < 0.0) {
    return "bad time " + quoted(words[0]) + " (expected seconds >= 0)";
  }
  if (event.time < previousTime) {
    return "time " + shortestNumberText(event.time) + " is earlier than the line before (" +
           shortestNumberText(previousTime) + ")";
  }
  if (words.size() < 2) return "missing command after the time";

  const std::string command = lower(words[1]);
  std::size_t expectedWords = 0;
  if (command == "press" || command == "release") {
    event.kind = command == "press" ? ScriptEvent::Press : ScriptEvent::Release;
    if (words.size() < 3) return quoted(words[1]) + " needs a key";
    event.key = keyFromName(upper(words[2]));
    if (event.key == Key::Unknown) return "unknown key " + quoted(words[2]);
    expectedWords = 3;
  } else if (command == "axis") {
    event.kind = ScriptEvent::Axis;
    if (words.size() < 4) return "'axis' needs a name and a value";
    if (!axisFromName(lower(words[2]), event.axis)) {
      return "unknown axis " + quoted(words[2]) + " (expected pitch, roll, yaw or throttle)";
    }
    if (!parseNumber(words[3], event.value)) return "bad axis value " + quoted(words[3]);
    if (event.value < -1.0 || event.value > 1.0) {
      return "axis value " + shortestNumberText(event.value) + " is outside [-1, 1]";
    }
    expectedWords = 4;
  } else if (command == "set") {
    event.kind = ScriptEvent::Set;
    if (words.size() < 4) return "'set' needs an option and a value";
    event.option = lower(words[2]);
    event.text = std::string(words[3]);
    if (const ParsedSettings p = setSetting(event.option, event.text, Settings{}); !p.ok()) return p.error;
    expectedWords = 4;
  } else {
    return "unknown command " + quoted(words[1]) + " (expected press, release, axis or set)";
  }
  if (words.size() > expectedWords) {
    return "unexpected " + quoted(words[expectedWords]) + " at the end of the line";
  }
  return {};
}

}  // namespace

ScriptParseResult parseInputScript(std::string_view text) {
  ScriptParseResult result;
  double previousTime = 0.0;
  int lineNumber = 0;
  std::size_t lineStart = 0;
  while (lineStart <= text.size()) {
    const std::size_t newline = std::min(text.find('\n', lineStart), text.size());
    std::string_view line = text.substr(lineStart, newline - lineStart);
    lineStart = newline + 1;
    ++lineNumber;

    line = line.substr(0, std::min(line.find('#'), line.size()));
    const std::vector<std::string_view> words = splitWords(line);  // '\r' is space too
    if (words.empty()) continue;

    ScriptEvent event;
    const std::string error = parseEvent(words, previousTime, event);
    if (!error.empty()) {
      result.events.clear();
      result.error = "line " + std::to_string(lineNumber) + ": " + error;
      result.errorLine = lineNumber;
      return result;
    }
    previousTime = event.time;
    result.events.push_back(std::move(event));
  }
  return result;
}

ScriptPlayer::ScriptPlayer(std::vector<ScriptEvent> events) : events_(std::move(events)) {
  // Parsed scripts are already in order; events built in code need not be.
  std::stable_sort(events_.begin(), events_.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.time < b.time; });
}

void ScriptPlayer::advanceTo(double time, const std::function<void(const ScriptEvent&)>& deliver) {
  while (next_ < events_.size() && events_[next_].time <= time) deliver(events_[next_++]);
}

}  // namespace sky
