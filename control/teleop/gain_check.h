#pragma once
// Configure-time checks of the diagonal gain vectors of the teleoperation blocks.
#include <cmath>
#include <stdexcept>
#include <string>

#include "control/math/pose6.h"

namespace moth::control::detail {

// Throws std::invalid_argument "<field>[i]: expected a number >= 0, got v".
inline void require_non_negative(const Vector6& gains, const char* field) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(gains(i)) || gains(i) < 0.0) {
      throw std::invalid_argument(std::string(field) + "[" + std::to_string(i) +
                                  "]: expected a number >= 0, got " + std::to_string(gains(i)));
    }
  }
}

}  // namespace moth::control::detail
