// Saving what the person changes in the HUD's panel: each save writes what changed since the
// last one on top of what the settings file (or the browser's storage) held, so values that
// came from the command line or a shared link stay this run's. Automation runs (--frames,
// unless --settings names a file) save nothing. A save that fails keeps the settings for this
// run and says so once for each reason (a file that is no file fails every save alike).
#pragma once

#include <string>

#include "core/config/settings.h"
#include "platform/platform.h"

namespace sky {

// What the settings file (or the browser's storage) held: as read, and its text.
struct StoredSettings {
  Settings settings;
  std::string text;
};

class SettingsKeeper {
 public:
  // `run`: this run's settings as it starts; `stored`: what the file or storage held.
  SettingsKeeper(const Settings& run, const StoredSettings& stored) : stored_(stored.settings), text_(stored.text), base_(run) {}

  enum class Saved { Nothing, Saved, Failed };
  // Saves the changes in `current`; on a failure said for the first time, `message` is the
  // line for the HUD (the host was warned too).
  Saved save(const Settings& current, Host& host, std::string& message);

 private:
  Settings stored_;    // what the settings file holds
  std::string text_;   // and its text: its comments and unknown keys are kept
  Settings base_;      // the settings as of the last save: the panel's edits since differ from it
  std::string error_;  // why the last save failed ("" when it worked)
};

}  // namespace sky
