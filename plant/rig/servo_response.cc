#include "plant/rig/servo_response.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace moth::plant {
namespace {

[[noreturn]] void bad(const char* where, const char* field, const char* expected, double got) {
  std::ostringstream out;
  out << where << "." << field << ": expected " << expected << ", got " << got;
  throw std::invalid_argument(out.str());
}

// exp(M) by scaling and squaring with a Taylor series (configure time; M is tiny and its norm
// after scaling is below 0.5, where 20 terms are exact to rounding).
Eigen::Matrix4d expm(const Eigen::Matrix4d& m) {
  const double norm = m.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  double scale = 1.0;
  while (norm * scale > 0.5) {
    scale *= 0.5;
    ++squarings;
  }
  const Eigen::Matrix4d a = m * scale;
  Eigen::Matrix4d term = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d sum = Eigen::Matrix4d::Identity();
  for (int k = 1; k <= 20; ++k) {
    term = (term * a / static_cast<double>(k)).eval();
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = (sum * sum).eval();
  return sum;
}

}  // namespace

void validate(const ServoResponseModel& model, const char* where) {
  if (!(std::isfinite(model.transport_delay_s) && model.transport_delay_s >= 0.0)) {
    bad(where, "transport_delay_s", "a non-negative number of seconds", model.transport_delay_s);
  }
  switch (model.dynamics) {
    case ServoResponseModel::Dynamics::kNone:
      break;
    case ServoResponseModel::Dynamics::kFirstOrder:
      if (!(std::isfinite(model.time_constant_s) && model.time_constant_s > 0.0)) {
        bad(where, "time_constant_s", "a positive number of seconds", model.time_constant_s);
      }
      break;
    case ServoResponseModel::Dynamics::kSecondOrder:
      if (!(std::isfinite(model.natural_frequency_hz) && model.natural_frequency_hz > 0.0)) {
        bad(where, "natural_frequency_hz", "a positive frequency", model.natural_frequency_hz);
      }
      if (!(std::isfinite(model.damping_ratio) && model.damping_ratio > 0.0)) {
        bad(where, "damping_ratio", "a positive damping ratio", model.damping_ratio);
      }
      break;
  }
}

double effective_delay_s(const ServoResponseModel& model) noexcept {
  switch (model.dynamics) {
    case ServoResponseModel::Dynamics::kFirstOrder:
      return model.transport_delay_s + model.time_constant_s;
    case ServoResponseModel::Dynamics::kSecondOrder:
      return model.transport_delay_s +
             2.0 * model.damping_ratio / (2.0 * std::numbers::pi * model.natural_frequency_hz);
    case ServoResponseModel::Dynamics::kNone:
      break;
  }
  return model.transport_delay_s;
}

void ServoAxis::configure(const ServoResponseModel& model, double period_s) {
  validate(model);
  if (!(std::isfinite(period_s) && period_s > 0.0)) {
    throw std::invalid_argument("servo period_s: expected a positive number of seconds, got " +
                                std::to_string(period_s));
  }
  period_s_ = period_s;
  dynamics_ = model.dynamics;
  time_constant_s_ = model.time_constant_s;
  const double periods = model.transport_delay_s / period_s;
  // A delay within 1e-9 periods of a whole number is that number (3 ms at 1 kHz is 3 periods,
  // not 2.9999999999999996).
  double whole = std::floor(periods + 1e-9);
  frac_ = periods - whole;
  if (frac_ < 1e-9) frac_ = 0.0;
  whole_ = static_cast<std::size_t>(whole);
  history_.assign(whole_ + 2, 0.0);
  head_ = 0;

  // Augmented system z = [x (2); u; du/dt], du/dt constant over the period.
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  if (dynamics_ == ServoResponseModel::Dynamics::kFirstOrder) {
    a(0, 0) = -1.0 / model.time_constant_s;
    b(0) = 1.0 / model.time_constant_s;
  } else if (dynamics_ == ServoResponseModel::Dynamics::kSecondOrder) {
    const double wn = 2.0 * std::numbers::pi * model.natural_frequency_hz;
    a << 0.0, 1.0, -wn * wn, -2.0 * model.damping_ratio * wn;
    b << 0.0, wn * wn;
  }
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner<2, 2>() = a;
  m.block<2, 1>(0, 2) = b;
  m(2, 3) = 1.0;
  const Eigen::Matrix4d e = expm(m * period_s);
  phi_ = e.topLeftCorner<2, 2>();
  gamma0_ = e.block<2, 1>(0, 2);
  gamma1_ = e.block<2, 1>(0, 3);  // multiplies du/dt
  reset(0.0);
}

void ServoAxis::reset(double y) noexcept {
  for (double& u : history_) u = y;
  head_ = 0;
  delayed_prev_ = y;
  x_ << y, 0.0;
  y_ = y;
  y_dot_ = 0.0;
}

double ServoAxis::delayed(std::size_t back_from_newest) const noexcept {
  const std::size_t n = history_.size();
  return history_[(head_ + n - back_from_newest) % n];
}

void ServoAxis::step(double u_next) noexcept {
  const std::size_t n = history_.size();
  head_ = (head_ + 1) % n;
  history_[head_] = u_next;
  const double u1 = (1.0 - frac_) * delayed(whole_) + frac_ * delayed(whole_ + 1);
  const double u0 = delayed_prev_;
  delayed_prev_ = u1;
  const double slope = (u1 - u0) / period_s_;
  switch (dynamics_) {
    case ServoResponseModel::Dynamics::kNone:
      y_ = u1;
      y_dot_ = slope;
      return;
    case ServoResponseModel::Dynamics::kFirstOrder:
      x_ = (phi_ * x_ + gamma0_ * u0 + gamma1_ * slope).eval();
      y_ = x_(0);
      y_dot_ = (u1 - y_) / time_constant_s_;
      return;
    case ServoResponseModel::Dynamics::kSecondOrder:
      x_ = (phi_ * x_ + gamma0_ * u0 + gamma1_ * slope).eval();
      y_ = x_(0);
      y_dot_ = x_(1);
      return;
  }
}

}  // namespace moth::plant
