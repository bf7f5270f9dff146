#include "app/settings_keeper.h"

namespace sky {

SettingsKeeper::Saved SettingsKeeper::save(const Settings& current, Host& host, std::string& message) {
  if (!usesSavedSettings(current)) return Saved::Nothing;  // automation runs leave no trace
  stored_ = withChangedSettings(base_, current, stored_);
  base_ = current;
  std::string error;
  text_ = updateSettingsText(text_, stored_);
  const bool ok = host.storeSettings(current.settingsPath, text_, error);
  if (!ok && error != error_) {
    host.warn("settings not saved (kept for this run): " + error);
    message = "Settings not saved: " + error;
  }
  error_ = error;
  return ok ? Saved::Saved : Saved::Failed;
}

}  // namespace sky
