// Reading a running figure back at an instant (sim/running_record.h).
#include "gaitforge/sim/running_record.h"

#include <gtest/gtest.h>

namespace gaitforge {
namespace {

TEST(RunningRecord, TheLastValueAtOrBeforeTheInstant) {
  const RunningRecord records = {{0.0, 1.0}, {1.0, 3.0}, {1.0, 4.0}, {2.0, 5.0}};
  EXPECT_EQ(valueUpTo(records, -1.0), 0.0);  // before the first record
  EXPECT_EQ(valueUpTo(records, 0.0), 1.0);
  EXPECT_EQ(valueUpTo(records, 0.5), 1.0);
  EXPECT_EQ(valueUpTo(records, 1.0), 4.0);   // of two at one time, the later
  EXPECT_EQ(valueUpTo(records, 1.999), 4.0);
  EXPECT_EQ(valueUpTo(records, 10.0), 5.0);
  EXPECT_EQ(valueUpTo({}, 1.0), 0.0);
}

}  // namespace
}  // namespace gaitforge
