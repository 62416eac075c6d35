// The collapsed-step monitor (dynamics/step_record.hpp): a run that crawls fails by name.
#include <gtest/gtest.h>

#include <vector>

#include "dynamics/step_record.hpp"
#include "tolerances.hpp"

using namespace vekta::dynamics;

namespace {
std::vector<StepRecord> steps(int n, double dt) {
  std::vector<StepRecord> r(static_cast<size_t>(n));
  for (StepRecord& s : r) s.dt = dt;
  return r;
}
}  // namespace

TEST(StepCollapse, CrawlingStepsAreACollapse) {
  // 400 steps of 0.03 (λ = 5, (10,8)), then 50 of 3e-5: the crawl seen at λ = 5 and Ca 75.
  std::vector<StepRecord> r = steps(400, 0.03);
  const std::vector<StepRecord> crawl = steps(kCollapseWindow, 3e-5);
  r.insert(r.end(), crawl.begin(), crawl.end());
  const std::optional<StepCollapse> c = step_collapse(r);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->mean_dt, 3e-5, vekta::tol::kMeanOfEqualSteps);  // a sum of 50 equal terms, over 50
  EXPECT_DOUBLE_EQ(c->median_dt, 0.03);
}

TEST(StepCollapse, ShortDipsAndSlowStartsAreNot) {
  // A dip of 49 small steps (a frame time, a Ca switch) does not fill the window.
  std::vector<StepRecord> r = steps(400, 0.03);
  const std::vector<StepRecord> dip = steps(kCollapseWindow - 1, 3e-5);
  r.insert(r.end(), dip.begin(), dip.end());
  r.push_back(steps(1, 0.03)[0]);
  EXPECT_FALSE(step_collapse(r).has_value());
  // A steady step 20x below the median (a slower phase of the run) is not a collapse either.
  std::vector<StepRecord> slow = steps(400, 0.03);
  const std::vector<StepRecord> tail = steps(kCollapseWindow, 0.03 / 20);
  slow.insert(slow.end(), tail.begin(), tail.end());
  EXPECT_FALSE(step_collapse(slow).has_value());
  // Too few steps to judge.
  EXPECT_FALSE(step_collapse(steps(4 * kCollapseWindow - 1, 1e-9)).has_value());
}
