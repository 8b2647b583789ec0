#include "control/teleop/operator_script.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "rt/core/alloc_guard.h"

namespace moth::control {
namespace {

using ::testing::HasSubstr;

Vector6 fx(double v) {
  Vector6 f = Vector6::Zero();
  f(0) = v;
  return f;
}

OperatorScriptModel step_and_ramp() {
  // 0 until 1 s, a step to 1.4 N at 1 s, a ramp to 2.8 N over 1-3 s, held.
  OperatorScriptModel m;
  m.time_s = {0.0, 1.0, 1.0, 3.0};
  m.master_force_N = {fx(0.0), fx(0.0), fx(1.4), fx(2.8)};
  return m;
}

TEST(OperatorScript, InterpolatesLinearlyBetweenBreakpointsAndStepsAtRepeatedTimes) {
  const OperatorScriptModel model = step_and_ramp();
  ASSERT_NO_THROW(validate(model));
  OperatorScriptData data;
  EXPECT_EQ(master_force_at(model, data, -1.0)(0), 0.0);  // before the first: the first value
  EXPECT_EQ(master_force_at(model, data, 0.5)(0), 0.0);
  EXPECT_EQ(master_force_at(model, data, 0.999)(0), 0.0);
  EXPECT_EQ(master_force_at(model, data, 1.0)(0), 1.4);  // the step's later value from t = 1 s
  EXPECT_NEAR(master_force_at(model, data, 2.0)(0), 2.1, 1e-15);
  EXPECT_EQ(master_force_at(model, data, 3.0)(0), 2.8);
  EXPECT_EQ(master_force_at(model, data, 100.0)(0), 2.8);  // after the last: held
  // Back in time: the cursor restarts.
  EXPECT_NEAR(master_force_at(model, data, 1.5)(0), 1.75, 1e-15);
}

TEST(OperatorScript, BadScriptsAreClearErrors) {
  OperatorScriptModel empty;
  EXPECT_THROW(validate(empty), std::invalid_argument);
  OperatorScriptModel backwards = step_and_ramp();
  backwards.time_s[3] = 0.5;
  try {
    validate(backwards);
    FAIL() << "decreasing times accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("breakpoint 3"));
    EXPECT_THAT(e.what(), HasSubstr("must not decrease"));
  }
  OperatorScriptModel mismatched = step_and_ramp();
  mismatched.master_force_N.pop_back();
  EXPECT_THROW(validate(mismatched), std::invalid_argument);
}

TEST(OperatorScript, EvaluationDoesNotAllocate) {
  const OperatorScriptModel model = step_and_ramp();
  OperatorScriptData data;
  double sum = 0.0;
  rt::AllocationCounter counter;
  for (int k = 0; k < 5000; ++k) sum += master_force_at(model, data, k * 0.001)(0);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace moth::control
