#include "core/report/startup_log.h"

namespace sky {

void StartupLog::step(const char* name, double seconds) {
  if (firstFrame_) return;
  steps_.emplace_back(name, seconds * 1000.0);
}

void StartupLog::firstFrame(double seconds) {
  if (firstFrame_) return;
  step("first-frame", seconds);
  firstFrame_ = true;
}

bool StartupLog::frameShown(double seconds, bool whole) {
  const bool first = !firstFrame_;
  firstFrame(seconds);
  if (whole) viewWhole(seconds);
  return first;
}

void StartupLog::viewWhole(double seconds) {
  if (whole_ || !firstFrame_) return;
  steps_.emplace_back("view-whole", seconds * 1000.0);
  whole_ = true;
}

}  // namespace sky
