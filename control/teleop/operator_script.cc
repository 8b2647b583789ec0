#include "control/teleop/operator_script.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace moth::control {

void validate(const OperatorScriptModel& model) {
  if (model.time_s.empty()) {
    throw std::invalid_argument("operator script: expected at least one breakpoint, got none");
  }
  if (model.time_s.size() != model.master_force_N.size()) {
    throw std::invalid_argument("operator script: " + std::to_string(model.time_s.size()) +
                                " times but " + std::to_string(model.master_force_N.size()) +
                                " forces");
  }
  for (std::size_t i = 0; i < model.time_s.size(); ++i) {
    const std::string where = "operator script: breakpoint " + std::to_string(i);
    if (!std::isfinite(model.time_s[i]) || !model.master_force_N[i].allFinite()) {
      throw std::invalid_argument(where + ": expected finite numbers");
    }
    if (i > 0 && model.time_s[i] < model.time_s[i - 1]) {
      throw std::invalid_argument(where + ": time " + std::to_string(model.time_s[i]) +
                                  " s is before the previous breakpoint's " +
                                  std::to_string(model.time_s[i - 1]) +
                                  " s (times must not decrease)");
    }
  }
}

Wrench6 master_force_at(const OperatorScriptModel& model, OperatorScriptData& data,
                        double time_s) noexcept {
  const std::size_t n = model.time_s.size();
  if (n == 0) return Wrench6::Zero();
  if (data.segment >= n || model.time_s[data.segment] > time_s) data.segment = 0;
  // Advance to the last breakpoint with t_i <= t (a step's later breakpoint wins).
  while (data.segment + 1 < n && model.time_s[data.segment + 1] <= time_s) ++data.segment;
  const std::size_t i = data.segment;
  // At or before t_i (before the first breakpoint, i = 0), or past the last: hold f_i.
  if (time_s <= model.time_s[i] || i + 1 == n) return model.master_force_N[i];
  const double span = model.time_s[i + 1] - model.time_s[i];  // > 0 here
  const double s = (time_s - model.time_s[i]) / span;
  return (1.0 - s) * model.master_force_N[i] + s * model.master_force_N[i + 1];
}

}  // namespace moth::control
