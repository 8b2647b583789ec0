#include "tools/operator/force_command.h"

#include <algorithm>

namespace moth::tools::op {

bool apply_key(const ForceCommandModel& model, const Key& key, ForceCommand& command) {
  int axis = -1;
  double sign = 1.0;
  switch (key.code) {
    case KeyCode::kRight:
      axis = 0;
      break;
    case KeyCode::kLeft:
      axis = 0;
      sign = -1.0;
      break;
    case KeyCode::kUp:
      axis = 1;
      break;
    case KeyCode::kDown:
      axis = 1;
      sign = -1.0;
      break;
    case KeyCode::kPageUp:
      axis = 2;
      break;
    case KeyCode::kPageDown:
      axis = 2;
      sign = -1.0;
      break;
    case KeyCode::kChar:
      if (key.ch == ' ' || key.ch == '0') {
        command = ForceCommand{};
        return true;
      }
      return false;
  }
  double& f = command.force_N[axis];
  f += sign * (key.shift ? model.large_step_N : model.step_N);
  f = std::clamp(f, -model.limit_N, model.limit_N);
  if (f > -1e-12 && f < 1e-12) f = 0.0;  // no "-0.00" after +step then -step
  return true;
}

}  // namespace moth::tools::op
