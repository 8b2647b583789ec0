#pragma once
// The safe stop of a velocity-driven device (the slave arm, the tables): from the velocity it
// was last commanded, a linear ramp to zero over kSafeStopRamp_s, the same duration for every
// axis and every device. So the command never jumps (a held pose or a zero velocity command
// would be a velocity step, which the rig's servos turn into a force spike on the F/T sensor),
// each device stops along the line it was moving on, and the hand and the tables that hold its
// grip, ramped down together from about the same speed, stay together (the grip spring sees only
// (v_arm - v_table) * kSafeStopRamp_s / 2).
//
// 0.5 s: at the scenarios' 0.01 m/s that is 0.02 m/s^2 and 2.5 mm of travel; at the arm's 0.25
// m/s speed limit 0.5 m/s^2 and 63 mm. It must stay well inside the executive's
// safe_stop_timeout_s (2 s by default) with the servos' few-ms lag after it.
#include "control/math/vector6.h"

namespace moth::hil {

inline constexpr double kSafeStopRamp_s = 0.5;

class SafeStopRamp {
 public:
  // Per axis: a twist [m/s; rad/s] for the arm, a pose rate [m/s; rpy rad/s] for the tables.
  using Vector6 = control::Vector6;

  // Starts the ramp from `velocity` (the last command before the stop). RT-safe.
  void begin(const Vector6& velocity) noexcept {
    initial_ = velocity;
    current_ = velocity;
    elapsed_s_ = 0.0;
    active_ = true;
  }
  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] bool finished() const noexcept { return active_ && elapsed_s_ >= kSafeStopRamp_s; }

  // Advances by one period; returns the velocity at its end (zero once the ramp is over).
  const Vector6& advance(double period_s) noexcept {
    elapsed_s_ += period_s;
    const double left = elapsed_s_ >= kSafeStopRamp_s ? 0.0 : 1.0 - elapsed_s_ / kSafeStopRamp_s;
    current_ = left * initial_;
    return current_;
  }
  // The velocity at the end of the last advance() (the initial one before any).
  [[nodiscard]] const Vector6& velocity() const noexcept { return current_; }

 private:
  Vector6 initial_{Vector6::Zero()};
  Vector6 current_{Vector6::Zero()};
  double elapsed_s_{};
  bool active_{};
};

}  // namespace moth::hil
