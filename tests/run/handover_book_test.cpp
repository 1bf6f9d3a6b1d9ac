// HandoverBook: which earlier run a phase with start_from starts from.
#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/run/runner.h"

namespace gaitforge {
namespace {

Handover endingWith(double gene) {
  Handover handover;
  handover.steps.push_back({study::PhaseSpec{}, {gene}});
  return handover;
}

TEST(HandoverBook, StartsFromTheSameOptimizerOrTheOneTheStudyNames) {
  HandoverBook book;
  book.add("stand", "ga", 1, endingWith(1.0));
  book.add("stand", "subplex", 1, endingWith(2.0));
  book.add("stand", "subplex", 2, endingWith(3.0));
  study::PhaseSpec next;
  next.name = "step";
  next.start_from = "stand";
  EXPECT_EQ(book.preludeFor(next, "ga", 1).front().genes.front(), 1.0);
  EXPECT_EQ(book.preludeFor(next, "subplex", 2).front().genes.front(), 3.0);
  next.start_optimizer = "subplex";
  EXPECT_EQ(book.preludeFor(next, "ga", 1).front().genes.front(), 2.0);
  EXPECT_EQ(book.preludeFor(next, "ga", 2).front().genes.front(), 3.0);
  EXPECT_THROW(book.preludeFor(next, "ga", 3), Error);  // no seed-3 run to start from
  study::PhaseSpec first;
  EXPECT_TRUE(book.preludeFor(first, "ga", 1).empty());
}

}  // namespace
}  // namespace gaitforge
