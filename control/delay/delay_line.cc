#include "control/delay/delay_line.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace moth::control {

std::size_t delay_samples(double delay_s, double period_s, const char* what) {
  const std::string name(what);
  if (!std::isfinite(period_s) || period_s <= 0.0) {
    throw std::invalid_argument(name + ": the period must be a positive number of seconds, got " +
                                std::to_string(period_s));
  }
  if (!std::isfinite(delay_s) || delay_s < 0.0) {
    throw std::invalid_argument(name + ": expected a delay >= 0 s, got " + std::to_string(delay_s));
  }
  if (delay_s > kMaxDelay_s) {
    throw std::invalid_argument(name + ": " + std::to_string(delay_s) + " s exceeds the longest " +
                                "supported delay of " + std::to_string(kMaxDelay_s) + " s");
  }
  const double periods = delay_s / period_s;
  const double whole = std::round(periods);
  if (std::abs(periods - whole) > 1e-6) {
    throw std::invalid_argument(name + ": " + std::to_string(delay_s) +
                                " s is not a whole number of periods of " +
                                std::to_string(period_s) + " s (the delay line is exact to the " +
                                "sample and does not round)");
  }
  return static_cast<std::size_t>(whole);
}

}  // namespace moth::control
