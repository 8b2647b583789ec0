#pragma once
// Identification of the tables' response delay from a commanded-versus-actual record
// (non-RT: runs once, after the calibration excitation).
//
// Model: an ARX fit for each candidate whole-sample transport delay d,
//   y[k] = sum_{i=1..na} a_i y[k-i] + sum_{j=0..nb-1} b_j u[k-d-j] + c,
// by linear least squares (normal equations, rank-revealing solve). The d with the smallest
// residual wins; its numerator taps absorb the fractional part of the delay. The reported delay
// is the model's low-frequency (DC group) delay,
//   tau = d + sum_j j*b_j / sum_j b_j + sum_i i*a_i / (1 - sum_i a_i)   [samples],
// which is what the energy balance of a slow contact (the CoR) and the compensation need, and
// which equals transport + T for a first-order lag, transport + 2*zeta/wn for a second-order one.
// (A cross-correlation peak is biased by a lag: it finds the phase delay at the excitation's
// dominant frequency, not this.)
//
// Sample convention: actual[k] is the pose reached at the end of the cycle in which
// commanded[k] was sent, so a plant without delay gives actual == commanded and tau = 0.
#include <string>
#include <vector>

namespace moth::control {

struct DelayFitOptions {
  int max_delay_samples{100};  // d is scanned over [0, max]
  int denominator_order{2};    // na (1 or 2 covers the "low-order dynamics" of a servo)
  int numerator_taps{3};       // nb
  int skip_samples{50};        // initial transient left out of the fit
};

struct DelayFit {
  double delay_s{};         // low-frequency delay tau
  int transport_samples{};  // d of the best fit
  double residual_rms{};    // of the equation error, in the signals' units
  double fit_percent{};     // 100 * (1 - |e| / |y - mean(y)|)
  std::vector<double> a;    // a_1..a_na
  std::vector<double> b;    // b_0..b_{nb-1}
};

// Throws std::invalid_argument on records of different or too short length, a non-positive
// period, an excitation with no variance, or bad options.
DelayFit identify_delay(const std::vector<double>& commanded, const std::vector<double>& actual,
                        double period_s, const DelayFitOptions& options = {});

}  // namespace moth::control
