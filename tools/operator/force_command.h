#pragma once
// The force the operator commands (f_m, the master force of the thesis' teleoperation,
// ch. 2), changed by keys: Right/Left +/- x, Up/Down +/- y, Page Up/Down +/- z, each by step_N,
// or by large_step_N with shift; space or 0 sets it to zero. Each component is clamped to
// +/- limit_N, the bound the run's operator input accepts.

#include "tools/operator/keys.h"

namespace moth::tools::op {

struct ForceCommandModel {
  double step_N = 0.5;
  double large_step_N = 5.0;
  double limit_N = 50.0;
};

struct ForceCommand {
  double force_N[3] = {0.0, 0.0, 0.0};
};

// Applies one key; returns whether it was a force key (the others are for the console).
bool apply_key(const ForceCommandModel& model, const Key& key, ForceCommand& command);

}  // namespace moth::tools::op
