#include "hil/dds/type_support.h"

#include <cstdio>

#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "moth_msgs/msg/CycleStats.h"
#include "moth_msgs/msg/ExecutiveState.h"
#include "moth_msgs/msg/OperatorInputStatus.h"
#include "sensor_msgs/msg/JointState.h"

namespace moth::hil::dds {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string str(const char* s) { return s == nullptr ? std::string() : std::string(s); }
std::string u64(unsigned long long v) { return std::to_string(v); }

// YAML-like text, as ros2 topic echo prints it.
struct Echo {
  std::string out;
  void line(int depth, const std::string& key, const std::string& value) {
    out.append(static_cast<std::size_t>(depth) * 2, ' ');
    out += key;
    out += ':';
    if (!value.empty()) out += ' ' + value;
    out += '\n';
  }
  void header(const std_msgs_msg_dds__Header_& h) {
    line(0, "header", "");
    line(1, "stamp", "");
    line(2, "sec", std::to_string(h.stamp.sec));
    line(2, "nanosec", std::to_string(h.stamp.nanosec));
    line(1, "frame_id", "'" + str(h.frame_id) + "'");
  }
  void xyz(int depth, const char* key, double x, double y, double z) {
    line(depth, key, "");
    line(depth + 1, "x", num(x));
    line(depth + 1, "y", num(y));
    line(depth + 1, "z", num(z));
  }
  void list(int depth, const char* key, const dds_sequence_double& s) {
    std::string v = "[";
    for (uint32_t i = 0; i < s._length; ++i) v += (i ? ", " : "") + num(s._buffer[i]);
    line(depth, key, v + "]");
  }
};

std::string stamp(const std_msgs_msg_dds__Header_& h) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t=%.3f", h.stamp.sec + 1e-9 * h.stamp.nanosec);
  return buf;
}
std::string vec(const char* name, double x, double y, double z) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s [%.4g %.4g %.4g]", name, x, y, z);
  return buf;
}

// WrenchStamped and TwistStamped are both a header and two Vector3s: one pair of printers.
template <class Vector3>
std::string two_vectors_summary(const std_msgs_msg_dds__Header_& h, const char* first_name,
                                const Vector3& first, const char* second_name,
                                const Vector3& second) {
  return stamp(h) + " " + vec(first_name, first.x, first.y, first.z) + " " +
         vec(second_name, second.x, second.y, second.z);
}
template <class Vector3>
std::string two_vectors_echo(const std_msgs_msg_dds__Header_& h, const char* field,
                             const char* first_name, const Vector3& first, const char* second_name,
                             const Vector3& second) {
  Echo e;
  e.header(h);
  e.line(0, field, "");
  e.xyz(1, first_name, first.x, first.y, first.z);
  e.xyz(1, second_name, second.x, second.y, second.z);
  return e.out;
}

// ---- geometry_msgs/WrenchStamped
std::string wrench_summary(const void* p) {
  const auto& m = *static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(p);
  return two_vectors_summary(m.header, "force", m.wrench.force, "torque", m.wrench.torque);
}
std::string wrench_echo(const void* p) {
  const auto& m = *static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(p);
  return two_vectors_echo(m.header, "wrench", "force", m.wrench.force, "torque", m.wrench.torque);
}
// ---- geometry_msgs/TwistStamped
std::string twist_summary(const void* p) {
  const auto& m = *static_cast<const geometry_msgs_msg_dds__TwistStamped_*>(p);
  return two_vectors_summary(m.header, "linear", m.twist.linear, "angular", m.twist.angular);
}
std::string twist_echo(const void* p) {
  const auto& m = *static_cast<const geometry_msgs_msg_dds__TwistStamped_*>(p);
  return two_vectors_echo(m.header, "twist", "linear", m.twist.linear, "angular", m.twist.angular);
}
// ---- geometry_msgs/PoseStamped
std::string pose_summary(const void* p) {
  const auto& m = *static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(p);
  const auto& x = m.pose.position;
  const auto& q = m.pose.orientation;
  char buf[96];
  std::snprintf(buf, sizeof buf, " q [%.4g %.4g %.4g %.4g]", q.x, q.y, q.z, q.w);
  return stamp(m.header) + " " + vec("position", x.x, x.y, x.z) + buf;
}
std::string pose_echo(const void* p) {
  const auto& m = *static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(p);
  Echo e;
  e.header(m.header);
  e.line(0, "pose", "");
  e.xyz(1, "position", m.pose.position.x, m.pose.position.y, m.pose.position.z);
  e.line(1, "orientation", "");
  e.line(2, "x", num(m.pose.orientation.x));
  e.line(2, "y", num(m.pose.orientation.y));
  e.line(2, "z", num(m.pose.orientation.z));
  e.line(2, "w", num(m.pose.orientation.w));
  return e.out;
}
// ---- sensor_msgs/JointState
std::string joints_summary(const void* p) {
  const auto& m = *static_cast<const sensor_msgs_msg_dds__JointState_*>(p);
  std::string s = stamp(m.header);
  for (uint32_t i = 0; i < m.name._length && i < m.position._length; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " %s=%.4g", m.name._buffer[i], m.position._buffer[i]);
    s += buf;
  }
  return s;
}
std::string joints_echo(const void* p) {
  const auto& m = *static_cast<const sensor_msgs_msg_dds__JointState_*>(p);
  Echo e;
  e.header(m.header);
  e.line(0, "name", "");
  for (uint32_t i = 0; i < m.name._length; ++i) e.out += "- " + str(m.name._buffer[i]) + "\n";
  e.list(0, "position", m.position);
  e.list(0, "velocity", m.velocity);
  e.list(0, "effort", m.effort);
  return e.out;
}
// ---- diagnostic_msgs/DiagnosticArray
std::string diagnostics_summary(const void* p) {
  const auto& m = *static_cast<const diagnostic_msgs_msg_dds__DiagnosticArray_*>(p);
  std::string s = stamp(m.header);
  for (uint32_t i = 0; i < m.status._length; ++i) {
    const auto& st = m.status._buffer[i];
    s += " | " + str(st.name) + ": " + str(st.message);
  }
  return s;
}
std::string diagnostics_echo(const void* p) {
  const auto& m = *static_cast<const diagnostic_msgs_msg_dds__DiagnosticArray_*>(p);
  Echo e;
  e.header(m.header);
  e.line(0, "status", "");
  for (uint32_t i = 0; i < m.status._length; ++i) {
    const auto& st = m.status._buffer[i];
    e.out += "- level: " + std::to_string(st.level) + "\n";
    e.line(1, "name", str(st.name));
    e.line(1, "message", "'" + str(st.message) + "'");
    e.line(1, "hardware_id", "'" + str(st.hardware_id) + "'");
    e.line(1, "values", "");
    for (uint32_t k = 0; k < st.values._length; ++k) {
      e.out += "  - key: " + str(st.values._buffer[k].key) + "\n";
      e.line(2, "value", "'" + str(st.values._buffer[k].value) + "'");
    }
  }
  return e.out;
}
// ---- moth_msgs
std::string state_summary(const void* p) {
  const auto& m = *static_cast<const moth_msgs_msg_dds__ExecutiveState_*>(p);
  std::string f = str(m.fault);
  return stamp(m.header) + " " + str(m.state) + (f.empty() ? "" : " (" + f + ")");
}
std::string state_echo(const void* p) {
  const auto& m = *static_cast<const moth_msgs_msg_dds__ExecutiveState_*>(p);
  Echo e;
  e.header(m.header);
  e.line(0, "state", str(m.state));
  e.line(0, "fault", "'" + str(m.fault) + "'");
  return e.out;
}
std::string stats_summary(const void* p) {
  const auto& m = *static_cast<const moth_msgs_msg_dds__CycleStats_*>(p);
  char buf[160];
  std::snprintf(buf, sizeof buf,
                " cycle %llu latency p99 %.1f us max %.1f us overruns %llu lost %llu",
                static_cast<unsigned long long>(m.cycle), m.wakeup_latency_p99_ns * 1e-3,
                m.wakeup_latency_max_ns * 1e-3, static_cast<unsigned long long>(m.overruns),
                static_cast<unsigned long long>(m.rows_lost));
  return stamp(m.header) + buf;
}
std::string stats_echo(const void* p) {
  const auto& m = *static_cast<const moth_msgs_msg_dds__CycleStats_*>(p);
  Echo e;
  e.header(m.header);
  e.line(0, "cycle", u64(m.cycle));
  e.line(0, "time_s", num(m.time_s));
  e.line(0, "wakeup_latency_p50_ns", std::to_string(m.wakeup_latency_p50_ns));
  e.line(0, "wakeup_latency_p99_ns", std::to_string(m.wakeup_latency_p99_ns));
  e.line(0, "wakeup_latency_max_ns", std::to_string(m.wakeup_latency_max_ns));
  e.line(0, "overruns", u64(m.overruns));
  e.line(0, "missed_slots", u64(m.missed_slots));
  e.line(0, "rows_lost", u64(m.rows_lost));
  return e.out;
}
std::string operator_summary(const void* p) {
  const auto& m = *static_cast<const moth_msgs_msg_dds__OperatorInputStatus_*>(p);
  char buf[200];
  std::snprintf(
      buf, sizeof buf, " received %llu accepted %llu rejected %llu/%llu/%llu stale %llu%s",
      static_cast<unsigned long long>(m.received), static_cast<unsigned long long>(m.accepted),
      static_cast<unsigned long long>(m.rejected_not_finite),
      static_cast<unsigned long long>(m.rejected_out_of_bounds),
      static_cast<unsigned long long>(m.rejected_not_armed),
      static_cast<unsigned long long>(m.stale_timeouts), m.stale ? " (stale now)" : "");
  return stamp(m.header) + buf;
}
std::string operator_echo(const void* p) {
  const auto& m = *static_cast<const moth_msgs_msg_dds__OperatorInputStatus_*>(p);
  Echo e;
  e.header(m.header);
  e.line(0, "received", u64(m.received));
  e.line(0, "accepted", u64(m.accepted));
  e.line(0, "rejected_not_finite", u64(m.rejected_not_finite));
  e.line(0, "rejected_out_of_bounds", u64(m.rejected_out_of_bounds));
  e.line(0, "rejected_not_armed", u64(m.rejected_not_armed));
  e.line(0, "stale_timeouts", u64(m.stale_timeouts));
  e.line(0, "stale", m.stale ? "true" : "false");
  e.line(0, "last_rejection", "'" + str(m.last_rejection) + "'");
  return e.out;
}

}  // namespace

const std::vector<TypeSupport>& known_types() {
  static const std::vector<TypeSupport> kTypes = {
      {"geometry_msgs::msg::dds_::WrenchStamped_", &geometry_msgs_msg_dds__WrenchStamped__desc,
       wrench_summary, wrench_echo},
      {"geometry_msgs::msg::dds_::TwistStamped_", &geometry_msgs_msg_dds__TwistStamped__desc,
       twist_summary, twist_echo},
      {"geometry_msgs::msg::dds_::PoseStamped_", &geometry_msgs_msg_dds__PoseStamped__desc,
       pose_summary, pose_echo},
      {"sensor_msgs::msg::dds_::JointState_", &sensor_msgs_msg_dds__JointState__desc,
       joints_summary, joints_echo},
      {"diagnostic_msgs::msg::dds_::DiagnosticArray_",
       &diagnostic_msgs_msg_dds__DiagnosticArray__desc, diagnostics_summary, diagnostics_echo},
      {"moth_msgs::msg::dds_::ExecutiveState_", &moth_msgs_msg_dds__ExecutiveState__desc,
       state_summary, state_echo},
      {"moth_msgs::msg::dds_::CycleStats_", &moth_msgs_msg_dds__CycleStats__desc, stats_summary,
       stats_echo},
      {"moth_msgs::msg::dds_::OperatorInputStatus_", &moth_msgs_msg_dds__OperatorInputStatus__desc,
       operator_summary, operator_echo},
  };
  return kTypes;
}

const TypeSupport* find_type_support(std::string_view dds_type_name) noexcept {
  for (const auto& t : known_types()) {
    if (dds_type_name == t.dds_type_name) return &t;
  }
  return nullptr;
}

std::string ros_type_of(std::string_view name) {
  const std::string_view marker = "::msg::dds_::";
  const auto at = name.find(marker);
  if (at == std::string_view::npos || name.empty() || name.back() != '_') return std::string(name);
  const std::string_view pkg = name.substr(0, at);
  const std::string_view type =
      name.substr(at + marker.size(), name.size() - at - marker.size() - 1);
  return std::string(pkg) + "/msg/" + std::string(type);
}

std::string ros_topic_of(std::string_view name) {
  if (name.rfind("rt/", 0) == 0) return std::string(name.substr(2));
  return std::string(name);
}

}  // namespace moth::hil::dds
