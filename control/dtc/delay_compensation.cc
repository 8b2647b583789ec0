#include "control/dtc/delay_compensation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/math/pose6.h"

namespace moth::control {
namespace {

constexpr double kMaxDelay_s = 1.0;

void check_delay(const char* field, double value) {
  if (!(std::isfinite(value) && value >= 0.0 && value <= kMaxDelay_s)) {
    std::ostringstream out;
    out << field << ": expected a delay in [0, " << kMaxDelay_s << "] s, got " << value;
    throw std::invalid_argument(out.str());
  }
}

// Advances `state` by `horizon_s` in steps of at most `step_s` with the wrench held.
void predict(const PayloadModel& payload, PayloadState& state, const Wrench& wrench,
             double horizon_s, double step_s) noexcept {
  double remaining = horizon_s;
  while (remaining > 1e-12) {
    const double h = std::min(step_s, remaining);
    step_payload(payload, state, wrench, h);
    remaining -= h;
  }
}

void write_axes(const PayloadState& state, int first, int count, TableCommand& out) noexcept {
  const Pose6 x = pose6_of(state);
  PoseRate6 x_dot;
  if (!x_dot_of(x, twist6_of(state), x_dot)) {
    // Gimbal lock of the roll-pitch-yaw chart: the rates are undefined; the tables' own limits
    // (|pitch| far below pi/2) fault long before this.
    x_dot.head<3>() = state.v_WB_W_mps;
    x_dot.tail<3>().setZero();
  }
  out.pose.segment(first, count) = x.segment(first, count);
  out.velocity.segment(first, count) = x_dot.segment(first, count);
}

}  // namespace

void validate(const DelayCompensationModel& model) {
  check_delay("compensation.delay_s", model.delay_s);
  if (model.hexa_delay_s >= 0.0 || !std::isfinite(model.hexa_delay_s)) {
    check_delay("compensation.hexa_delay_s", model.hexa_delay_s);
  }
  if (!(std::isfinite(model.prediction_step_s) && model.prediction_step_s > 0.0)) {
    std::ostringstream out;
    out << "compensation.prediction_step_s: expected a positive number of seconds, got "
        << model.prediction_step_s;
    throw std::invalid_argument(out.str());
  }
}

void table_command(const DelayCompensationModel& model, const PayloadModel& payload,
                   const PayloadState& state, const Wrench& wrench, TableCommand& out) noexcept {
  if (!model.enabled) {
    write_axes(state, 0, 6, out);
    return;
  }
  const double xy_delay_s = model.delay_s;
  const double hexa_delay_s = model.hexa_delay_s < 0.0 ? model.delay_s : model.hexa_delay_s;
  // Integrate to the nearer horizon, write its axes, then on to the farther one.
  const bool xy_first = xy_delay_s <= hexa_delay_s;
  const double near_s = xy_first ? xy_delay_s : hexa_delay_s;
  const double far_s = xy_first ? hexa_delay_s : xy_delay_s;
  PayloadState ahead = state;
  predict(payload, ahead, wrench, near_s, model.prediction_step_s);
  if (xy_first) {
    write_axes(ahead, 0, 2, out);
  } else {
    write_axes(ahead, 2, 4, out);
  }
  predict(payload, ahead, wrench, far_s - near_s, model.prediction_step_s);
  if (xy_first) {
    write_axes(ahead, 2, 4, out);
  } else {
    write_axes(ahead, 0, 2, out);
  }
}

}  // namespace moth::control
