#pragma once
// The scripted operator: a piecewise-linear master force f_m(t) (thesis §2.4: "instead of human
// teleoperation, the step input of the reference velocity"; §2.5.4 / Fig. 2.15: a human's
// input, here replayed from a script). DDS and keyboard input come with the DDS issue.
//
// Breakpoints (t_i, f_i) with non-decreasing times. Between breakpoints f_m is interpolated
// linearly; two breakpoints at the same time make a step (the later value holds from that time
// on). Before the first breakpoint f_m is the first value, after the last one the last value.
#include <cstddef>
#include <vector>

#include "control/math/pose6.h"

namespace moth::control {

struct OperatorScriptModel {
  std::vector<double> time_s;           // t_i, non-decreasing
  std::vector<Wrench6> master_force_N;  // f_i = f_m(t_i)  [N; Nm]
};

// Throws std::invalid_argument on no breakpoints, different list lengths, a non-finite value, or
// a time smaller than the one before it (naming the breakpoint index).
void validate(const OperatorScriptModel& model);

struct OperatorScriptData {
  std::size_t segment{};  // the breakpoint at or before the last time asked (a cursor)
};

// f_m(t). Times normally increase from call to call, so the cursor makes this O(1); a time in the
// past restarts the search from the beginning. RT-safe: no allocation.
[[nodiscard]] Wrench6 master_force_at(const OperatorScriptModel& model, OperatorScriptData& data,
                                      double time_s) noexcept;

}  // namespace moth::control
