#pragma once
// One servo axis: transport delay, then a linear lag of order 0, 1 or 2 (unity DC gain).
//
//   y(s)/u(s) = e^{-s*Td} * G(s),  G = 1 | 1/(1 + sT) | wn^2/(s^2 + 2*zeta*wn*s + wn^2)
//
// The command samples u_k are taken as the values of a piecewise-linear u(t) (first-order hold).
// The transport delay reads u(t - Td) by linear interpolation in a history sized at configure;
// the lag is advanced by the exact discretisation of that linear segment (matrix exponential of
// the system augmented with u and du/dt). So a ramp is reproduced exactly with the delay
// effective_delay_s() = Td + T (first order) or Td + 2*zeta/wn (second order).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace moth::plant {

struct ServoResponseModel {
  enum class Dynamics : std::uint8_t { kNone, kFirstOrder, kSecondOrder };
  double transport_delay_s{};
  Dynamics dynamics{Dynamics::kNone};
  double time_constant_s{};       // kFirstOrder: T > 0
  double natural_frequency_hz{};  // kSecondOrder: wn/2pi > 0
  double damping_ratio{};         // kSecondOrder: zeta > 0
};

// Throws std::invalid_argument naming the field on a negative or non-finite delay or a
// non-positive time constant / frequency / damping for the chosen dynamics.
void validate(const ServoResponseModel& model, const char* where = "response");

// Low-frequency (group) delay: Td + T, or Td + 2*zeta/wn.
[[nodiscard]] double effective_delay_s(const ServoResponseModel& model) noexcept;

class ServoAxis {
 public:
  // Allocates the delay history. Throws on a bad model or period.
  void configure(const ServoResponseModel& model, double period_s);
  // At rest at y (history filled with y).
  void reset(double y) noexcept;
  // One period: u_next is the command for the end of the period. RT-safe.
  void step(double u_next) noexcept;
  [[nodiscard]] double position() const noexcept { return y_; }
  [[nodiscard]] double velocity() const noexcept { return y_dot_; }

 private:
  [[nodiscard]] double delayed(std::size_t back_from_newest) const noexcept;

  double period_s_{};
  // Transport delay = (whole_ + frac_) periods.
  std::size_t whole_{};
  double frac_{};
  std::vector<double> history_;  // ring of commands, newest at head_
  std::size_t head_{};
  double delayed_prev_{};  // u(t_k - Td)
  ServoResponseModel::Dynamics dynamics_{ServoResponseModel::Dynamics::kNone};
  // x_{k+1} = Phi x_k + Gamma0 * u_k + Gamma1 * (u_{k+1} - u_k) / h; y = x(0), y_dot = x(1)
  // (first order: y_dot from the ODE).
  Eigen::Matrix2d phi_{Eigen::Matrix2d::Identity()};
  Eigen::Vector2d gamma0_{Eigen::Vector2d::Zero()};
  Eigen::Vector2d gamma1_{Eigen::Vector2d::Zero()};
  Eigen::Vector2d x_{Eigen::Vector2d::Zero()};
  double time_constant_s_{};
  double y_{};
  double y_dot_{};
};

}  // namespace moth::plant
