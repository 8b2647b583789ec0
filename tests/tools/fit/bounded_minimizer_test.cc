// NLopt's Nelder-Mead through minimize_in_box: functions whose minimum is known, inside the box
// and on its edge, and the same evaluations on every call.
#include "tools/fit/bounded_minimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace moth::tools::fit {
namespace {

TEST(BoundedMinimizer, FindsRosenbrocksMinimumInsideTheBox) {
  // min at (1, 1), value 0; the classic start (-1.2, 1) goes round the banana valley.
  const Objective rosenbrock = [](const std::vector<double>& x) {
    return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
  };
  MinimizerOptions options;
  options.max_evaluations = 2000;
  options.relative_tolerance = 1e-12;
  options.x_tolerance = 1e-9;
  const MinimizerResult r =
      minimize_in_box(rosenbrock, {-1.2, 1.0}, {-2.0, -2.0}, {2.0, 2.0}, options);
  EXPECT_NEAR(r.x[0], 1.0, 1e-3);
  EXPECT_NEAR(r.x[1], 1.0, 2e-3);
  EXPECT_LT(r.value, 1e-6);
  EXPECT_LE(r.evaluations, options.max_evaluations);
}

TEST(BoundedMinimizer, StopsOnTheBoundWhenTheMinimumIsOutside) {
  // (x - 3)^2 + (y + 1)^2 on [0, 2] x [0, 5]: the box's closest point (2, 0), value 2.
  const Objective f = [](const std::vector<double>& x) {
    return std::pow(x[0] - 3.0, 2) + std::pow(x[1] + 1.0, 2);
  };
  MinimizerOptions options;
  options.max_evaluations = 500;
  options.relative_tolerance = 1e-12;
  const MinimizerResult r = minimize_in_box(f, {1.0, 2.0}, {0.0, 0.0}, {2.0, 5.0}, options);
  EXPECT_NEAR(r.x[0], 2.0, 1e-6);
  EXPECT_NEAR(r.x[1], 0.0, 1e-6);
  EXPECT_NEAR(r.value, 2.0, 1e-9);
}

TEST(BoundedMinimizer, SameStartSameEvaluations) {
  std::vector<std::vector<double>> seen[2];
  for (auto& trace : seen) {
    const Objective f = [&trace](const std::vector<double>& x) {
      trace.push_back(x);
      return std::pow(x[0] - 0.3, 2) + 3.0 * std::pow(x[1] - 0.7, 2) + 0.1 * x[0] * x[1];
    };
    (void)minimize_in_box(f, {0.9, 0.1}, {0.0, 0.0}, {1.0, 1.0}, MinimizerOptions{});
  }
  ASSERT_EQ(seen[0].size(), seen[1].size());
  for (std::size_t i = 0; i < seen[0].size(); ++i) EXPECT_EQ(seen[0][i], seen[1][i]) << i;
}

TEST(BoundedMinimizer, TheBudgetIsKeptAndSaid) {
  const Objective f = [](const std::vector<double>& x) { return std::cos(7 * x[0]) + x[0] * x[0]; };
  MinimizerOptions options;
  options.max_evaluations = 5;
  const MinimizerResult r = minimize_in_box(f, {0.5}, {-2.0}, {2.0}, options);
  EXPECT_EQ(r.evaluations, 5u);
  EXPECT_EQ(r.stop_reason, "evaluation budget used");
}

TEST(BoundedMinimizer, BadBoundsAndObjectiveErrorsAreReported) {
  const Objective f = [](const std::vector<double>& x) { return x[0]; };
  EXPECT_THROW((void)minimize_in_box(f, {0.0}, {1.0}, {1.0}, MinimizerOptions{}),
               std::invalid_argument);
  EXPECT_THROW((void)minimize_in_box(f, {0.0, 1.0}, {0.0}, {1.0}, MinimizerOptions{}),
               std::invalid_argument);
  const Objective throws = [](const std::vector<double>&) -> double {
    throw std::runtime_error("scenario exploded");
  };
  try {
    (void)minimize_in_box(throws, {0.5}, {0.0}, {1.0}, MinimizerOptions{});
    FAIL() << "expected the objective's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "scenario exploded");
  }
}

}  // namespace
}  // namespace moth::tools::fit
