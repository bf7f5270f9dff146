#include <gtest/gtest.h>

#include "core/io/number_text.h"

namespace sky {
namespace {

TEST(NumberText, ReadsWholeFiniteDecimalsOnly) {
  double v = 0.0;
  EXPECT_TRUE(parseNumber("0.5", v));
  EXPECT_EQ(v, 0.5);
  EXPECT_TRUE(parseNumber("-3e2", v));
  EXPECT_EQ(v, -300.0);
  EXPECT_TRUE(parseNumber("+.25", v));
  EXPECT_EQ(v, 0.25);
  for (const char* bad : {"", " 1", "1 ", "1,5", "0x10", "inf", "nan", "1e400", "1.5.2", "--1"}) {
    v = 7.0;
    EXPECT_FALSE(parseNumber(bad, v)) << bad;
    EXPECT_EQ(v, 7.0) << bad << ": left as it was";
  }
}

TEST(NumberText, WritesTheShortestTextThatReadsBack) {
  EXPECT_EQ(shortestNumberText(0.1), "0.1");
  EXPECT_EQ(shortestNumberText(-1.0000001), "-1.0000001");
  EXPECT_EQ(shortestNumberText(2.0), "2");
  for (const double x : {1.0 / 3.0, 6144.0, 1e-7, 12345.678901234567}) {
    double back = 0.0;
    ASSERT_TRUE(parseNumber(shortestNumberText(x), back));
    EXPECT_EQ(back, x);
  }
}

}  // namespace
}  // namespace sky
