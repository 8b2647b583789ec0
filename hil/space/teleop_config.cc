#include "hil/space/teleop_config.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hil/space/layered_reader.h"

namespace moth::hil {
namespace {

using config::Range;
using Vector6 = control::Vector6;

void read_vector6(config::Map& map, const std::string& key, Vector6& v, Range range) {
  if (!map.has(key)) return;
  const std::vector<double> read = map.numbers(key, 6, range);
  if (read.size() == 6) v = Eigen::Map<const Vector6>(read.data());
}

struct Gains {
  Vector6 force_scale{Vector6::Ones()};
  Vector6 force_feedback_gain{Vector6::Zero()};
  Vector6 coupling_gain{Vector6::Zero()};
  Vector6 damping{Vector6::Zero()};
  Vector6 contact_stiffness{Vector6::Zero()};
  Vector6 contact_damping{Vector6::Zero()};
  bool force_feedback{true};
  double delay_s{};
};

void read_gain_keys(config::Map& map, const config::Document&, Gains& g) {
  (void)map.string_or("name", "");
  (void)map.string_or("source", "");
  const Range nn = Range::non_negative();
  read_vector6(map, "force_scale", g.force_scale, nn);
  read_vector6(map, "force_feedback_gain_mps_per_N", g.force_feedback_gain, nn);
  read_vector6(map, "coupling_gain_per_s", g.coupling_gain, nn);
  read_vector6(map, "damping", g.damping, nn);
  read_vector6(map, "contact_stiffness_N_per_m", g.contact_stiffness, nn);
  read_vector6(map, "contact_damping_Ns_per_m", g.contact_damping, nn);
  g.force_feedback = map.boolean_or("force_feedback", g.force_feedback);
  g.delay_s = map.number_or("delay_s", g.delay_s, Range::non_negative());
}

struct RigKeys {
  plant::SlaveRigModel model;
};

void read_rig_keys(config::Map& map, const config::Document&, RigKeys& r) {
  (void)map.string_or("name", "");
  plant::SlaveRigModel& m = r.model;
  if (auto arm = map.map_if("slave_arm")) {
    m.arm.time_constant_s =
        arm->number_or("time_constant_s", m.arm.time_constant_s, Range::non_negative());
    read_vector6(*arm, "max_speed", m.arm.max_speed, Range::positive());
    arm->done();
  }
  if (auto grip = map.map_if("grip")) {
    read_vector6(*grip, "stiffness", m.grip.stiffness, Range::non_negative());
    read_vector6(*grip, "damping", m.grip.damping, Range::non_negative());
    grip->done();
  }
  if (auto ft = map.map_if("ft_sensor")) {
    read_vector6(*ft, "bias", m.ft.bias, Range::any());
    read_vector6(*ft, "noise_std", m.ft.noise_std, Range::non_negative());
    read_vector6(*ft, "resolution", m.ft.resolution, Range::non_negative());
    read_vector6(*ft, "range", m.ft.range, Range::positive());
    m.ft.seed = static_cast<std::uint64_t>(
        ft->integer_or("seed", static_cast<long>(m.ft.seed), 0, std::numeric_limits<long>::max()));
    ft->done();
  }
}

template <class F>
void check(config::Map& map, F&& validate_fn) {
  try {
    validate_fn();
  } catch (const std::invalid_argument& e) {
    map.where().error(e.what());
  }
}

}  // namespace

TeleopConfig read_teleop(config::Map& map, const config::Document& doc) {
  Gains g;
  read_layered(map, doc, g, read_gain_keys);
  TeleopConfig c;
  c.slave_law.force_scale = g.force_scale;
  c.slave_law.force_feedback_gain = g.force_feedback_gain;
  c.slave_law.coupling_gain = g.coupling_gain;
  c.slave_law.damping = g.damping;
  c.slave_law.force_feedback = g.force_feedback;
  // The virtual arm's law "is almost the same as the slave arm control law" (§2.3.2): the same
  // G, K_s, D and the same feedback switch, without the coupling term.
  c.virtual_arm.force_scale = g.force_scale;
  c.virtual_arm.force_feedback_gain = g.force_feedback_gain;
  c.virtual_arm.damping = g.damping;
  c.virtual_arm.force_feedback = g.force_feedback;
  c.contact.stiffness = g.contact_stiffness;
  c.contact.damping = g.contact_damping;
  c.delay_s = g.delay_s;
  check(map, [&] { control::validate(c.slave_law); });
  check(map, [&] { control::validate(c.contact); });
  return c;
}

control::OperatorScriptModel read_operator(config::Map& map) {
  control::OperatorScriptModel script;
  config::List rows = map.list("master_force_N");
  if (rows.size() == 0) {
    rows.where().error(
        "expected at least one breakpoint [t_s, f_x] or [t_s, fx, fy, fz, tx, ty, tz]");
    return script;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double> row = rows.numbers_at(i, 0, Range::any());
    if (row.size() != 2 && row.size() != 7) {
      rows.where_at(i).error("expected [t_s, f_x] or [t_s, fx, fy, fz, tx, ty, tz], got " +
                             std::to_string(row.size()) + " numbers");
      continue;
    }
    Vector6 f = Vector6::Zero();
    for (std::size_t j = 1; j < row.size(); ++j) f(static_cast<int>(j - 1)) = row[j];
    if (!script.time_s.empty() && row[0] < script.time_s.back()) {
      rows.where_at(i).error("time " + std::to_string(row[0]) + " s is before the previous " +
                             "breakpoint's " + std::to_string(script.time_s.back()) +
                             " s (times must not decrease)");
    }
    script.time_s.push_back(row[0]);
    script.master_force_N.push_back(f);
  }
  return script;
}

plant::SlaveRigModel read_slave_rig(config::Map& map, const config::Document& doc) {
  RigKeys r;
  read_layered(map, doc, r, read_rig_keys);
  check(map, [&] {
    plant::validate(r.model.arm);
    plant::validate(r.model.grip);
    plant::validate(r.model.ft);
  });
  return r.model;
}

TeleopMetricsConfig read_teleop_metrics(config::Map& map) {
  TeleopMetricsConfig m;
  if (map.has("momentum_window_s")) {
    const std::vector<double> w = map.numbers("momentum_window_s", 2, Range::non_negative());
    if (w.size() == 2) {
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
