#include "hil/space/teleop_config.h"

#include <vector>

namespace moth::hil {

TeleopMetricsConfig read_teleop_metrics(config::Map& map) {
  using config::Range;
  TeleopMetricsConfig m;
  if (map.has("momentum_window_s")) {
    const std::size_t before = map.error_count();
    const std::vector<double> w = map.numbers("momentum_window_s", 2, Range::non_negative());
    if (map.error_count() == before) {
      if (!(w[1] > w[0])) {
        map.where("momentum_window_s").error("expected [start_s, end_s] with end after start");
      }
      m.momentum_check = true;
      m.window_start_s = w[0];
      m.window_end_s = w[1];
    }
  }
  m.settle_band = map.number_or("settle_band", m.settle_band, Range::closed(1e-6, 1.0));
  return m;
}

}  // namespace moth::hil
