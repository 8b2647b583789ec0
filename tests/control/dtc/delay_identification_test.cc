// Identification of a response delay from commanded vs actual records of known systems.
#include "control/dtc/delay_identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace moth::control {
namespace {

constexpr double kDt = 0.001;

// Chirp 0.2 -> 8 Hz over `duration_s`, amplitude 2 mm: the calibration's excitation.
std::vector<double> chirp(double duration_s) {
  const int n = static_cast<int>(duration_s / kDt);
  std::vector<double> u(n);
  const double f0 = 0.2, f1 = 8.0;
  for (int k = 0; k < n; ++k) {
    const double t = k * kDt;
    const double phase = 2 * std::numbers::pi * (f0 * t + 0.5 * (f1 - f0) / duration_s * t * t);
    u[k] = 0.002 * std::sin(phase);
  }
  return u;
}

// u delayed by `delay_samples` (fractional: linear interpolation), then a discrete filter
// y[k] = sum a_i y[k-i] + sum b_j x[k-j] with unity DC gain.
std::vector<double> respond(const std::vector<double>& u, double delay_samples,
                            const std::vector<double>& a, const std::vector<double>& b) {
  const int n = static_cast<int>(u.size());
  const int whole = static_cast<int>(std::floor(delay_samples));
  const double frac = delay_samples - whole;
  std::vector<double> x(n, 0.0), y(n, 0.0);
  for (int k = 0; k < n; ++k) {
    const double u0 = k - whole >= 0 ? u[k - whole] : 0.0;
    const double u1 = k - whole - 1 >= 0 ? u[k - whole - 1] : 0.0;
    x[k] = (1 - frac) * u0 + frac * u1;
    double acc = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (k - 1 - static_cast<int>(i) >= 0) acc += a[i] * y[k - 1 - i];
    }
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (k - static_cast<int>(j) >= 0) acc += b[j] * x[k - j];
    }
    y[k] = acc;
  }
  return y;
}

void add_noise(std::vector<double>& y, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double& v : y) v += noise(rng);
}

TEST(DelayIdentification, PureWholeSampleDelay) {
  const auto u = chirp(20.0);
  const auto y = respond(u, 3.0, {}, {1.0});
  const DelayFit fit = identify_delay(u, y, kDt);
  // Noise-free, but the default structure (na = 2, nb = 3) is over-parametrised for a pure
  // delay: the normal equations are nearly singular (the rank decision at 1e-12 leaves ~1e-4
  // relative of slack in the DC delay). 1e-4 relative is 0.3 us.
  EXPECT_NEAR(fit.delay_s, 0.003, 1e-4 * 0.003);
  EXPECT_GT(fit.fit_percent, 99.99);
}

TEST(DelayIdentification, FractionalDelay) {
  const auto u = chirp(20.0);
  const auto y = respond(u, 2.37, {}, {1.0});
  const DelayFit fit = identify_delay(u, y, kDt);
  // Linear interpolation is an FIR (1-f, f): its DC group delay is exactly f samples.
  EXPECT_NEAR(fit.delay_s, 0.00237, 1e-4 * 0.00237);  // see PureWholeSampleDelay
}

TEST(DelayIdentification, DelayPlusFirstOrderLag) {
  const auto u = chirp(20.0);
  const double tc = 0.004;
  const double a = std::exp(-kDt / tc);
  // y[k] = a y[k-1] + (1-a) x[k-1]: DC delay 1 + a/(1-a) samples on top of the transport.
  const auto y = respond(u, 2.0, {a}, {0.0, 1.0 - a});
  const double truth_s = (2.0 + 1.0 + a / (1.0 - a)) * kDt;
  const DelayFit fit = identify_delay(u, y, kDt);
  EXPECT_NEAR(fit.delay_s, truth_s, 1e-4 * truth_s);  // see PureWholeSampleDelay
}

TEST(DelayIdentification, DelayPlusSecondOrderLagWithNoise) {
  // Poles 0.93 +- 0.12i (about 19 Hz, zeta ~0.5 at 1 kHz), unity DC gain; 1 um white noise on
  // the measured pose (an encoder-class resolution) against a 2 mm excitation. Equation-error
  // bias at this SNR (~1e-3 in variance) stays below 1 % of the delay.
  const double re = 0.93, im = 0.12;
  const double a1 = 2 * re, a2 = -(re * re + im * im);
  const double g = 1.0 - a1 - a2;
  const auto u = chirp(20.0);
  auto y = respond(u, 2.5, {a1, a2}, {0.5 * g, 0.5 * g});
  const double truth_s = (2.5 + 0.5 + (a1 + 2 * a2) / (1 - a1 - a2)) * kDt;
  add_noise(y, 1e-6, 7);
  const DelayFit fit = identify_delay(u, y, kDt);
  std::printf("second order + noise: truth %.6f s, fit %.6f s (d=%d, fit %.3f %%)\n", truth_s,
              fit.delay_s, fit.transport_samples, fit.fit_percent);
  EXPECT_NEAR(fit.delay_s, truth_s, 0.01 * truth_s);
}

TEST(DelayIdentification, FirstOrderFitWithNoiseIsStableWhenOverParametrised) {
  // A first-order plant fitted with the default second-order structure: the extra pole and zero
  // nearly cancel; the DC delay must not care.
  const auto u = chirp(20.0);
  const double a = std::exp(-kDt / 0.001);
  auto y = respond(u, 2.0, {a}, {0.0, 1.0 - a});
  const double truth_s = (3.0 + a / (1.0 - a)) * kDt;
  add_noise(y, 1e-6, 11);
  const DelayFit fit = identify_delay(u, y, kDt);
  std::printf("first order + noise: truth %.6f s, fit %.6f s\n", truth_s, fit.delay_s);
  EXPECT_NEAR(fit.delay_s, truth_s, 0.01 * truth_s);
}

std::string error_of(const std::vector<double>& u, const std::vector<double>& y, double dt) {
  try {
    (void)identify_delay(u, y, dt);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DelayIdentification, RejectsBadRecords) {
  const auto u = chirp(5.0);
  EXPECT_NE(error_of(u, std::vector<double>(u.size() - 1, 0.0), kDt).find("differ in length"),
            std::string::npos);
  EXPECT_NE(error_of(std::vector<double>(5000, 1.0), std::vector<double>(5000, 1.0), kDt)
                .find("no excitation"),
            std::string::npos);
  EXPECT_NE(error_of(u, u, 0.0).find("positive period_s"), std::string::npos);
  EXPECT_NE(
      error_of(std::vector<double>(200, 0.0), std::vector<double>(200, 0.0), kDt).find("too short"),
      std::string::npos);
}

}  // namespace
}  // namespace moth::control
