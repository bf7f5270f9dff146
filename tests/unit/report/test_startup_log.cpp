// The start's steps, as the stats and the page's bench read them: in order, in milliseconds, the
// start's own steps closed by the first frame, the whole view told once after it.
#include <gtest/gtest.h>

#include "core/report/startup_log.h"

namespace sky {
namespace {

TEST(StartupLog, KeepsTheStartsStepsInOrderUntilTheFirstFrameAndTheWholeViewOnce) {
  StartupLog log;
  log.viewWhole(0.1);  // before the first frame: no whole view yet to tell
  log.step("window", 0.25);
  log.step("world", 0.5);
  log.firstFrame(0.75);
  log.step("world", 2.0);  // a new world later in the run is no start
  log.firstFrame(2.5);
  EXPECT_FALSE(log.whole());
  log.viewWhole(1.0);
  log.viewWhole(3.0);
  EXPECT_TRUE(log.whole());
  const std::vector<std::pair<std::string, double>> want = {
      {"window", 250.0}, {"world", 500.0}, {"first-frame", 750.0}, {"view-whole", 1000.0}};
  EXPECT_EQ(log.steps(), want);
}

TEST(StartupLog, TellsTheFirstFrameOnceAndTheWholeViewWhenItComes) {
  StartupLog log;
  log.step("scene", 0.1);
  EXPECT_TRUE(log.frameShown(0.2, false)) << "the first frame is for the host to hear of";
  EXPECT_FALSE(log.frameShown(0.3, false));
  EXPECT_FALSE(log.frameShown(0.4, true));
  EXPECT_FALSE(log.frameShown(0.5, true));
  const std::vector<std::pair<std::string, double>> want = {{"scene", 100.0}, {"first-frame", 200.0}, {"view-whole", 400.0}};
  EXPECT_EQ(log.steps(), want);
}

}  // namespace
}  // namespace sky
