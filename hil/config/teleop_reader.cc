#include "hil/config/teleop_reader.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "control/delay/delay_line.h"
#include "hil/config/layered.h"
#include "hil/config/vector_values.h"

namespace moth::hil::config {
namespace {

struct TeleopKeys {
  TeleopConfig config;            // the slave law and the contact; the arm is derived after
  std::optional<Where> delay_at;  // where a valid delay_s was last given
};

void read_gain_keys(Map& map, const Document&, TeleopKeys& keys) {
  (void)map.string_or("name", "");
  (void)map.string_or("source", "");
  control::SlaveArmLawModel& law = keys.config.slave_law;
  control::VirtualContactModel& contact = keys.config.contact;
  const Range nn = Range::non_negative();
  (void)read_vector<6>(map, "force_scale", law.force_scale, nn);
  (void)read_vector<6>(map, "force_feedback_gain_mps_per_N", law.force_feedback_gain, nn);
  (void)read_vector<6>(map, "coupling_gain_per_s", law.coupling_gain, nn);
  (void)read_vector<6>(map, "damping", law.damping, nn);
  (void)read_vector<6>(map, "contact_stiffness_N_per_m", contact.stiffness, nn);
  (void)read_vector<6>(map, "contact_damping_Ns_per_m", contact.damping, nn);
  law.force_feedback = map.boolean_or("force_feedback", law.force_feedback);
  if (map.has("delay_s")) {
    const std::size_t before = map.error_count();
    const double delay_s = map.number("delay_s", Range::closed(0.0, control::kMaxDelay_s));
    if (map.error_count() == before) {
      keys.config.delay_s = delay_s;
      keys.delay_at = map.where("delay_s");
    }
  }
}

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

TeleopConfig read_teleop(Map& map, const Document& doc, double period_s) {
  TeleopKeys keys;
  read_layered(map, doc, keys, read_gain_keys);
  TeleopConfig& c = keys.config;
  // The delay line is exact to the sample (control/delay/delay_line.h): a delay it cannot
  // represent is refused here, at the key, rather than rounded (same 1e-6 period tolerance).
  if (keys.delay_at && period_s > 0.0) {
    const double periods = c.delay_s / period_s;
    if (std::abs(periods - std::round(periods)) > 1e-6) {
      keys.delay_at->error("expected a whole number of periods of " + seconds_text(period_s) +
                           " s (the delay line is exact to the sample and does not round), got " +
                           seconds_text(c.delay_s));
    }
  }
  // The virtual arm's law "is almost the same as the slave arm control law" (§2.3.2): the same
  // G, K_s, D and the same feedback switch, without the coupling term.
  c.virtual_arm.force_scale = c.slave_law.force_scale;
  c.virtual_arm.force_feedback_gain = c.slave_law.force_feedback_gain;
  c.virtual_arm.damping = c.slave_law.damping;
  c.virtual_arm.force_feedback = c.slave_law.force_feedback;
  return c;
}

control::OperatorScriptModel read_operator(Map& map) {
  control::OperatorScriptModel script;
  List rows = map.list("master_force_N");
  if (rows.size() == 0) {
    if (rows.present()) {
      rows.where().error(
          "expected at least one breakpoint [t_s, f_x] or [t_s, fx, fy, fz, tx, ty, tz]");
    }
    return script;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t before = map.error_count();
    const std::vector<double> row = rows.numbers_at(i, 0, Range::any());
    if (map.error_count() != before) continue;  // a bad number, reported
    if (row.size() != 2 && row.size() != 7) {
      rows.where_at(i).error("expected [t_s, f_x] or [t_s, fx, fy, fz, tx, ty, tz], got " +
                             std::to_string(row.size()) + " numbers");
      continue;
    }
    control::Vector6 f = control::Vector6::Zero();
    for (std::size_t j = 1; j < row.size(); ++j) f(static_cast<int>(j - 1)) = row[j];
    if (!script.time_s.empty() && row[0] < script.time_s.back()) {
      rows.where_at(i).error("time " + seconds_text(row[0]) + " s is before the previous " +
                             "breakpoint's " + seconds_text(script.time_s.back()) +
                             " s (times must not decrease)");
    }
    script.time_s.push_back(row[0]);
    script.master_force_N.push_back(f);
  }
  return script;
}

}  // namespace moth::hil::config
