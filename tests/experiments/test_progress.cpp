// The progress line's estimate of the time left, above all for a resumed run.
#include <gtest/gtest.h>

#include <cmath>

#include "common/progress.hpp"

namespace forage {
namespace {

TEST(Progress, RemainingTimeIsThisProcessRateTimesWhatIsLeft) {
  // 10 of 40 units in 20 s: 2 s a unit, 30 units left.
  EXPECT_DOUBLE_EQ(Progress::remaining_seconds(20.0, 10, 40, 0), 60.0);
}

TEST(Progress, ResumedUnitsDoNotCountTowardTheRate) {
  // Resumed at 30 of 40; 2 more units took 20 s here: 10 s a unit, 8 left. Counting the 30
  // earlier units as this process's work would claim 20 * 8 / 32 = 5 s.
  EXPECT_DOUBLE_EQ(Progress::remaining_seconds(20.0, 32, 40, 30), 80.0);
}

TEST(Progress, NoEstimateBeforeAUnitIsDoneHere) {
  EXPECT_TRUE(std::isnan(Progress::remaining_seconds(5.0, 0, 40, 0)));
  EXPECT_TRUE(std::isnan(Progress::remaining_seconds(5.0, 30, 40, 30)));
  EXPECT_EQ(Progress::format_duration(Progress::remaining_seconds(5.0, 30, 40, 30)), "?");
}

TEST(Progress, DurationsReadAsHoursMinutesSeconds) {
  EXPECT_EQ(Progress::format_duration(42.4), "42s");
  EXPECT_EQ(Progress::format_duration(62.0), "1m02s");
  EXPECT_EQ(Progress::format_duration(3725.0), "1h02m");
}

}  // namespace
}  // namespace forage
