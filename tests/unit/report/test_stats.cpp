// Frame statistics and the JSON they are written as.
#include <gtest/gtest.h>

#include "core/report/frame_report.h"
#include "core/report/stats.h"

namespace sky {
namespace {

TEST(Stats, JsonObjectEscapesAndFormats) {
  JsonObject o;
  o.add("frames", 3).add("name", "a\"b\\c\n").add("ok", true).add("x", 0.5).addArray("p", {1.0, -2.5});
  EXPECT_EQ(o.str(), R"({"frames":3,"name":"a\"b\\c\n","ok":true,"x":0.5,"p":[1,-2.5]})");
}

TEST(Stats, FrameTimerMeanWorstAndHistory) {
  FrameTimer t;
  t.record(0.010);
  t.record(0.030);
  EXPECT_EQ(t.frames(), 2);
  EXPECT_NEAR(t.meanMs(), 20.0, 1e-9);
  EXPECT_NEAR(t.worstMs(), 30.0, 1e-9);
  const auto h = t.historyMs();
  EXPECT_NEAR(h[FrameTimer::kHistory - 1], 30.0f, 1e-4f);
  EXPECT_NEAR(h[FrameTimer::kHistory - 2], 10.0f, 1e-4f);
}

TEST(Stats, RecentIsTheLastSecondsMeanRateAndWorstFrame) {
  FrameTimer t;
  for (int i = 0; i < 50; ++i) t.record(0.100);  // ten frames a second...
  for (int i = 0; i < 30; ++i) t.record(0.020);  // ...then fifty: the last 0.6 s
  t.record(0.250);                               // and one slow frame
  const FrameTimer::Recent r = t.recent();
  // The last second: the slow frame, the 30 quick ones (0.6 s), two of the slow ones before.
  EXPECT_NEAR(r.fps, 33.0 / (0.25 + 0.6 + 0.2), 1e-6);
  EXPECT_NEAR(r.worstMs, 250.0, 1e-3);
  EXPECT_EQ(FrameTimer{}.recent().fps, 0.0);
}

TEST(Stats, FrameReportJsonHasTheFieldsTestsRead) {
  FrameReport r;
  r.frames = 7;
  r.simTime = 1.5;
  r.position = {1.0, 2.0, 3.0};
  r.crashed = true;
  r.terrain = "continents";
  const std::string json = toJson(r);
  for (const char* field : {"\"frames\":7", "\"simTime\":1.5", "\"position\":[1,2,3]", "\"crashed\":true", "\"terrain\":\"continents\"",
                            "\"pendingTiles\":", "\"holeFrames\":", "\"loadedFrame\":", "\"cameraPosition\":"}) {
    EXPECT_NE(json.find(field), std::string::npos) << field << " in " << json;
  }
}

}  // namespace
}  // namespace sky
