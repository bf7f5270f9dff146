// The landings kept between runs (core/report/landing_records.h): each runway's softest, read
// back as written, a harder landing leaving the record alone, lines that are not records dropped,
// and no more than the most kept.
#include <gtest/gtest.h>

#include <string>

#include "core/report/landing_records.h"

namespace sky {
namespace {

TEST(LandingRecords, KeepEachRunwaysSoftestAndReadBackAsWritten) {
  LandingRecords r;
  EXPECT_LT(r.best(1, "Lindunis 18/36"), 0.0);
  EXPECT_TRUE(r.add(1, "Lindunis 18/36", 1.5));
  EXPECT_FALSE(r.add(1, "Lindunis 18/36", 2.0)) << "a harder landing is no record";
  EXPECT_TRUE(r.add(1, "Lindunis 18/36", 0.84));
  EXPECT_TRUE(r.add(7, "Lindunis 18/36", 2.5)) << "another world's runway of the same name";
  EXPECT_TRUE(r.add(1, "Tamanros 01/19", 1.25));
  EXPECT_DOUBLE_EQ(r.best(1, "Lindunis 18/36"), 0.84);
  EXPECT_DOUBLE_EQ(r.best(7, "Lindunis 18/36"), 2.5);
  EXPECT_EQ(r.text(), "1 1.25 Tamanros 01/19\n7 2.5 Lindunis 18/36\n1 0.84 Lindunis 18/36\n");
  const LandingRecords back = LandingRecords::parse(r.text());
  EXPECT_EQ(back.text(), r.text());
  EXPECT_DOUBLE_EQ(back.best(1, "Tamanros 01/19"), 1.25);
}

TEST(LandingRecords, DropLinesThatAreNoRecords) {
  const LandingRecords r = LandingRecords::parse(
      "1 0.5 Lindunis 18/36\r\n"   // a Windows line end
      "x 0.5 Nowhere 01/19\n"      // no seed
      "1 -2 Backwards 09/27\n"     // no negative sink rate
      "1.5 1 Half 09/27\n"         // no fractional seed
      "4294967296 1 Past 09/27\n"  // past a 32-bit seed
      "2 1\n"                      // no runway
      "\n"
      "1 0.9 Lindunis 18/36\n"     // the same runway again: the first line is its record
      "3 1e0 Helsel 16/34");      // no line end
  ASSERT_EQ(r.records().size(), 2u) << r.text();
  EXPECT_DOUBLE_EQ(r.best(1, "Lindunis 18/36"), 0.5);
  EXPECT_DOUBLE_EQ(r.best(3, "Helsel 16/34"), 1.0);
}

TEST(LandingRecords, KeepNoMoreThanTheMostBetteredLatest) {
  LandingRecords r;
  for (std::size_t i = 0; i <= kMaxLandingRecords; ++i) r.add(1, "Field " + std::to_string(i), 1.0);
  EXPECT_EQ(r.records().size(), kMaxLandingRecords);
  EXPECT_LT(r.best(1, "Field 0"), 0.0) << "the oldest was not dropped";
  EXPECT_DOUBLE_EQ(r.best(1, "Field " + std::to_string(kMaxLandingRecords)), 1.0);
  EXPECT_EQ(LandingRecords::parse(r.text()).records().size(), kMaxLandingRecords);
}

}  // namespace
}  // namespace sky
