#pragma once
// The check every optimizer's repeatability tests share: two runs are the same run, bit for
// bit (EXPECT_EQ on doubles is exact), in their result and every history row but wall time.
#include <gtest/gtest.h>

#include "gaitforge/opt/optimizer.h"

namespace gaitforge::test_support {

inline void expectSameRun(const OptimizationResult& a, const OptimizationResult& b) {
  EXPECT_EQ(a.best_genes, b.best_genes);
  EXPECT_EQ(a.best_encoded, b.best_encoded);
  EXPECT_EQ(a.best_fitness, b.best_fitness);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.failed_evaluations, b.failed_evaluations);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    const GenerationRecord& x = a.history[g];
    const GenerationRecord& y = b.history[g];
    EXPECT_EQ(x.generation, y.generation);
    EXPECT_EQ(x.evaluations, y.evaluations);
    EXPECT_EQ(x.failed, y.failed);
    EXPECT_EQ(x.best, y.best) << "generation " << g;
    EXPECT_EQ(x.mean, y.mean) << "generation " << g;
    EXPECT_EQ(x.median, y.median) << "generation " << g;
    EXPECT_EQ(x.worst, y.worst) << "generation " << g;
    EXPECT_EQ(x.best_so_far, y.best_so_far) << "generation " << g;
  }
}

}  // namespace gaitforge::test_support
