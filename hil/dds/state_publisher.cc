#include "hil/dds/state_publisher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/dds/operator_input.h"
#include "hil/dds/qos.h"
#include "hil/dds/stamp.h"
#include "hil/dds/topic_names.h"
#include "moth_msgs/msg/CycleStats.h"
#include "moth_msgs/msg/ExecutiveState.h"
#include "sensor_msgs/msg/JointState.h"

namespace moth::hil::dds {

// A table topic bound to the row: for every number of the message, a column of the row (>= 0)
// or the constant of the table (-1).
struct StatePublisher::Bound {
  TopicSpec spec;
  dds_entity_t writer = 0;
  std::uint64_t every_n_rows = 1;
  double rate_hz = 0.0;
  std::array<int, 6> column{-1, -1, -1, -1, -1, -1};
  // JointState: columns per joint (position, velocity, effort), and the message's storage.
  std::vector<std::array<int, 3>> joint_columns;
  std::vector<char*> names;
  std::vector<double> position, velocity, effort;
  bool has_velocity = false, has_effort = false;
  std::atomic<std::uint64_t> written{0};
  std::atomic<std::uint64_t> write_errors{0};

  [[nodiscard]] double value(const rt::RowView& row, int column_index,
                             const FieldSource& source) const noexcept {
    return column_index >= 0 ? row.values[static_cast<std::size_t>(column_index)] : source.constant;
  }
};

namespace {

const dds_topic_descriptor_t& descriptor(MessageKind kind) {
  switch (kind) {
    case MessageKind::kWrenchStamped:
      return geometry_msgs_msg_dds__WrenchStamped__desc;
    case MessageKind::kTwistStamped:
      return geometry_msgs_msg_dds__TwistStamped__desc;
    case MessageKind::kPoseStamped:
      return geometry_msgs_msg_dds__PoseStamped__desc;
    case MessageKind::kJointState:
      return sensor_msgs_msg_dds__JointState__desc;
  }
  throw std::logic_error("descriptor: unknown message kind");
}

dds_entity_t make_writer(dds_entity_t participant, const dds_topic_descriptor_t& type,
                         const std::string& ros_name, const dds_qos_t* qos) {
  const dds_entity_t topic =
      dds_create_topic(participant, &type, dds_topic_name(ros_name).c_str(), nullptr, nullptr);
  if (topic < 0) {
    throw std::runtime_error("dds: cannot create topic " + ros_name + " (" + dds_strretcode(topic) +
                             ")");
  }
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  if (writer < 0) {
    throw std::runtime_error("dds: cannot create a writer of " + ros_name + " (" +
                             dds_strretcode(writer) + ")");
  }
  return writer;
}

// R = Rz(yaw) Ry(pitch) Rx(roll) as a unit quaternion (x, y, z, w).
geometry_msgs_msg_dds__Quaternion_ quaternion_from_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(0.5 * roll), sr = std::sin(0.5 * roll);
  const double cp = std::cos(0.5 * pitch), sp = std::sin(0.5 * pitch);
  const double cy = std::cos(0.5 * yaw), sy = std::sin(0.5 * yaw);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Owns the strings a DiagnosticArray's char* point to.
struct DiagnosticBuilder {
  struct Status {
    std::uint8_t level = 0;
    std::string name, message;
    std::vector<std::pair<std::string, std::string>> values;
  };
  std::vector<Status> statuses;

  void write(dds_entity_t writer, double time_s) {
    std::vector<std::vector<diagnostic_msgs_msg_dds__KeyValue_>> kvs(statuses.size());
    std::vector<diagnostic_msgs_msg_dds__DiagnosticStatus_> out(statuses.size());
    static char kEmpty[] = "";
    for (std::size_t i = 0; i < statuses.size(); ++i) {
      for (auto& [k, v] : statuses[i].values) {
        kvs[i].push_back({const_cast<char*>(k.c_str()), const_cast<char*>(v.c_str())});
      }
      auto& s = out[i];
      s.level = statuses[i].level;
      s.name = const_cast<char*>(statuses[i].name.c_str());
      s.message = const_cast<char*>(statuses[i].message.c_str());
      s.hardware_id = kEmpty;
      s.values._length = s.values._maximum = static_cast<uint32_t>(kvs[i].size());
      s.values._buffer = kvs[i].data();
      s.values._release = false;
    }
    diagnostic_msgs_msg_dds__DiagnosticArray_ msg{};
    set_stamp(msg.header, time_s, kEmpty);
    msg.status._length = msg.status._maximum = static_cast<uint32_t>(out.size());
    msg.status._buffer = out.data();
    msg.status._release = false;
    (void)dds_write(writer, &msg);
  }
};

}  // namespace

StatePublisher::StatePublisher(dds_entity_t participant, const PublicationConfig& config,
                               rt::Executive& executive, const OperatorInputSubscriber* op)
    : executive_(executive), operator_(op), config_(config) {
  const rt::ExecutiveConfig& exec = executive.config();
  period_s_ = static_cast<double>(exec.period_ns) * 1e-9;
  row_rate_hz_ = 1.0 / (period_s_ * std::max(1, exec.log_every_n_cycles));
  auto column_of = [&](const FieldSource& f) -> int {
    return f.signal.empty() ? -1 : executive.signals().index_of(f.signal);
  };
  const UniqueQos state_qos(state_stream_qos());
  for (const TopicSpec& spec : config_.topics) {
    std::string missing;
    for (const auto& s : spec.signals()) {
      if (executive.signals().index_of(s) < 0) {
        missing = s;
        break;
      }
    }
    if (!missing.empty()) {
      skipped_.push_back({spec.ros_name, missing});
      continue;
    }
    auto b = std::make_unique<Bound>();
    b->spec = spec;
    const double wanted = spec.rate_hz > 0 ? spec.rate_hz : row_rate_hz_;
    b->every_n_rows = static_cast<std::uint64_t>(std::max(1.0, std::round(row_rate_hz_ / wanted)));
    b->rate_hz = row_rate_hz_ / static_cast<double>(b->every_n_rows);
    for (int i = 0; i < 6; ++i) b->column[i] = column_of(spec.axes[i]);
    for (const auto& j : spec.joints) {
      b->joint_columns.push_back(
          {column_of(j.position), column_of(j.velocity), column_of(j.effort)});
      b->has_velocity = b->has_velocity || !j.velocity.signal.empty();
      b->has_effort = b->has_effort || !j.effort.signal.empty();
    }
    for (auto& j : b->spec.joints) b->names.push_back(j.name.data());
    b->position.assign(spec.joints.size(), 0.0);
    b->velocity.assign(b->has_velocity ? spec.joints.size() : 0, 0.0);
    b->effort.assign(b->has_effort ? spec.joints.size() : 0, 0.0);
    b->writer = make_writer(participant, descriptor(spec.kind), spec.ros_name, state_qos.get());
    bound_.push_back(std::move(b));
  }
  const UniqueQos latched(status_qos());
  state_writer_ = make_writer(participant, moth_msgs_msg_dds__ExecutiveState__desc,
                              "/moth/executive/state", latched.get());
  stats_writer_ = make_writer(participant, moth_msgs_msg_dds__CycleStats__desc,
                              "/moth/executive/cycle_stats", state_qos.get());
  diagnostics_writer_ = make_writer(participant, diagnostic_msgs_msg_dds__DiagnosticArray__desc,
                                    "/moth/diagnostics", latched.get());
  consumer_ = &executive.add_row_consumer("dds");
}

StatePublisher::~StatePublisher() {
  if (thread_.joinable()) thread_.join();
}

void StatePublisher::start() {
  thread_ = std::thread([this] { thread_main(); });
}

void StatePublisher::join() {
  if (thread_.joinable()) thread_.join();
  if (consumer_ != nullptr) final_ = snapshot();  // the executive still exists here
  consumer_ = nullptr;
}

StatePublisher::ExecutiveSnapshot StatePublisher::snapshot() const {
  const rt::CycleStats& stats = executive_.stats();
  ExecutiveSnapshot s;
  s.latency = rt::summarize(stats.wakeup_latency);
  s.compute = rt::summarize(stats.compute_time);
  s.cycles = stats.cycles.load(std::memory_order_relaxed);
  s.overruns = stats.overruns.load(std::memory_order_relaxed);
  s.missed_slots = stats.missed_slots.load(std::memory_order_relaxed);
  return s;
}

std::vector<TopicReport> StatePublisher::topics() const {
  std::vector<TopicReport> out;
  for (const auto& b : bound_) {
    out.push_back({b->spec.ros_name, ros_type_name(b->spec.kind), b->rate_hz, b->written.load(),
                   b->write_errors.load()});
  }
  return out;
}

void StatePublisher::thread_main() {
  const double stats_every_s = 1.0 / config_.status.cycle_stats_hz;
  const double diagnostics_every_s = 1.0 / config_.status.diagnostics_hz;
  double next_stats_s = 0.0;
  double next_diagnostics_s = 0.0;
  rt::State last_state = rt::State::kConfigured;
  bool state_sent = false;
  for (;;) {
    // Read before draining: rows pushed before close() are all in the ring by then.
    const bool closed = consumer_->closed();
    const std::size_t n = consumer_->drain([this](const rt::RowView& row) { publish_row(row); });
    rows_read_.store(consumer_->rows_read(), std::memory_order_relaxed);
    rows_lost_.store(consumer_->rows_lost(), std::memory_order_relaxed);
    const rt::State state = executive_.state();
    if (!state_sent || state != last_state) {
      publish_state(rt::to_string(state), "", last_time_s_);
      last_state = state;
      state_sent = true;
    }
    if (n > 0 && last_time_s_ >= next_stats_s) {
      publish_cycle_stats(snapshot(), last_cycle_, last_time_s_);
      next_stats_s = last_time_s_ + stats_every_s;
    }
    if (n > 0 && last_time_s_ >= next_diagnostics_s) {
      publish_diagnostics(snapshot(), last_time_s_, rt::to_string(state), "");
      next_diagnostics_s = last_time_s_ + diagnostics_every_s;
    }
    if (closed) break;
    // Half a period: rows are taken in batches of one or two in real time, and a stepped cycle
    // waiting on a full ring (>= 1 s of rows) is released long before it notices.
    if (n == 0) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

void StatePublisher::publish_row(const rt::RowView& row) {
  last_cycle_ = row.cycle;
  last_time_s_ = row.time_s;
  const std::uint64_t index = rows_seen_++;
  for (auto& bp : bound_) {
    Bound& b = *bp;
    if (index % b.every_n_rows != 0) continue;
    auto v = [&](int i) { return b.value(row, b.column[i], b.spec.axes[i]); };
    char* frame = b.spec.frame_id.data();
    dds_return_t rc = DDS_RETCODE_OK;
    switch (b.spec.kind) {
      case MessageKind::kWrenchStamped: {
        geometry_msgs_msg_dds__WrenchStamped_ m{};
        set_stamp(m.header, row.time_s, frame);
        m.wrench.force = {v(0), v(1), v(2)};
        m.wrench.torque = {v(3), v(4), v(5)};
        rc = dds_write(b.writer, &m);
        break;
      }
      case MessageKind::kTwistStamped: {
        geometry_msgs_msg_dds__TwistStamped_ m{};
        set_stamp(m.header, row.time_s, frame);
        m.twist.linear = {v(0), v(1), v(2)};
        m.twist.angular = {v(3), v(4), v(5)};
        rc = dds_write(b.writer, &m);
        break;
      }
      case MessageKind::kPoseStamped: {
        geometry_msgs_msg_dds__PoseStamped_ m{};
        set_stamp(m.header, row.time_s, frame);
        m.pose.position = {v(0), v(1), v(2)};
        m.pose.orientation = b.spec.has_orientation
                                 ? quaternion_from_rpy(v(3), v(4), v(5))
                                 : geometry_msgs_msg_dds__Quaternion_{0, 0, 0, 1};
        rc = dds_write(b.writer, &m);
        break;
      }
      case MessageKind::kJointState: {
        for (std::size_t j = 0; j < b.joint_columns.size(); ++j) {
          const auto& c = b.joint_columns[j];
          const auto& src = b.spec.joints[j];
          b.position[j] = b.value(row, c[0], src.position);
          if (b.has_velocity) b.velocity[j] = b.value(row, c[1], src.velocity);
          if (b.has_effort) b.effort[j] = b.value(row, c[2], src.effort);
        }
        sensor_msgs_msg_dds__JointState_ m{};
        set_stamp(m.header, row.time_s, frame);
        auto seq = [](auto& s, auto& values) {
          s._length = s._maximum = static_cast<uint32_t>(values.size());
          s._buffer = values.data();
          s._release = false;
        };
        seq(m.name, b.names);
        seq(m.position, b.position);
        seq(m.velocity, b.velocity);
        seq(m.effort, b.effort);
        rc = dds_write(b.writer, &m);
        break;
      }
    }
    if (rc == DDS_RETCODE_OK) {
      b.written.store(b.written.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    } else {
      b.write_errors.store(b.write_errors.load(std::memory_order_relaxed) + 1,
                           std::memory_order_relaxed);
    }
  }
}

void StatePublisher::publish_state(const char* state, const std::string& fault, double time_s) {
  moth_msgs_msg_dds__ExecutiveState_ m{};
  static char kEmpty[] = "";
  set_stamp(m.header, time_s, kEmpty);
  std::string s = state;
  std::string f = fault;
  m.state = s.data();
  m.fault = f.data();
  (void)dds_write(state_writer_, &m);
}

void StatePublisher::publish_cycle_stats(const ExecutiveSnapshot& stats, std::uint64_t cycle,
                                         double time_s) {
  const rt::StatsSummary& latency = stats.latency;
  moth_msgs_msg_dds__CycleStats_ m{};
  static char kEmpty[] = "";
  set_stamp(m.header, time_s, kEmpty);
  m.cycle = cycle;
  m.time_s = time_s;
  m.wakeup_latency_p50_ns = static_cast<int64_t>(latency.p50_ns);
  m.wakeup_latency_p99_ns = static_cast<int64_t>(latency.p99_ns);
  m.wakeup_latency_max_ns = static_cast<int64_t>(latency.max_ns);
  m.overruns = stats.overruns;
  m.missed_slots = stats.missed_slots;
  m.rows_lost = rows_lost_.load(std::memory_order_relaxed);
  (void)dds_write(stats_writer_, &m);
}

void StatePublisher::publish_diagnostics(const ExecutiveSnapshot& stats, double time_s,
                                         const char* state, const std::string& fault) {
  const rt::StatsSummary& latency = stats.latency;
  const rt::StatsSummary& compute = stats.compute;
  DiagnosticBuilder d;
  // Levels as diagnostic_msgs/DiagnosticStatus: OK 0, WARN 1, ERROR 2.
  const std::string st = state;
  d.statuses.push_back({static_cast<std::uint8_t>(st == "fault" ? 2 : 0),
                        "moth: executive",
                        fault.empty() ? st : st + ": " + fault,
                        {{"state", st},
                         {"cycles", std::to_string(stats.cycles)},
                         {"time_s", format(time_s)},
                         {"period_s", format(period_s_)}}});
  const std::uint64_t overruns = stats.overruns;
  d.statuses.push_back({static_cast<std::uint8_t>(overruns > 0 ? 1 : 0),
                        "moth: cycle",
                        overruns > 0 ? std::to_string(overruns) + " overruns" : "on time",
                        {{"wakeup_latency_p50_us", format(latency.p50_ns * 1e-3)},
                         {"wakeup_latency_p99_us", format(latency.p99_ns * 1e-3)},
                         {"wakeup_latency_max_us", format(latency.max_ns * 1e-3)},
                         {"compute_p50_us", format(compute.p50_ns * 1e-3)},
                         {"compute_p99_us", format(compute.p99_ns * 1e-3)},
                         {"compute_max_us", format(compute.max_ns * 1e-3)},
                         {"overruns", std::to_string(overruns)},
                         {"missed_slots", std::to_string(stats.missed_slots)}}});
  const std::uint64_t lost = rows_lost_.load();
  DiagnosticBuilder::Status pub{static_cast<std::uint8_t>(lost > 0 ? 2 : 0),
                                "moth: dds publisher",
                                lost > 0 ? std::to_string(lost) + " snapshots lost" : "ok",
                                {{"rows_read", std::to_string(rows_read_.load())},
                                 {"lost_snapshots", std::to_string(lost)},
                                 {"topics", std::to_string(bound_.size())}}};
  d.statuses.push_back(std::move(pub));
  if (operator_ != nullptr) {
    const OperatorInputCounts c = operator_->counts();
    const bool warn = c.rejected() > 0 || c.stale;
    d.statuses.push_back(
        {static_cast<std::uint8_t>(warn ? 1 : 0),
         "moth: operator input",
         c.stale ? "stale: f_m is zero"
                 : (c.rejected() > 0 ? std::to_string(c.rejected()) + " samples rejected" : "ok"),
         {{"received", std::to_string(c.received)},
          {"accepted", std::to_string(c.accepted)},
          {"rejected_not_finite", std::to_string(c.rejected_not_finite)},
          {"rejected_out_of_bounds", std::to_string(c.rejected_out_of_bounds)},
          {"rejected_not_armed", std::to_string(c.rejected_not_armed)},
          {"stale_timeouts", std::to_string(c.stale_timeouts)}}});
  }
  d.write(diagnostics_writer_, time_s);
}

void StatePublisher::publish_final(const rt::RunResult& result) {
  publish_state(rt::to_string(result.state), result.fault, result.sim_time_s);
  publish_cycle_stats(final_, last_cycle_, result.sim_time_s);
  publish_diagnostics(final_, result.sim_time_s, rt::to_string(result.state), result.fault);
  // Reliable, latched: give the readers matched now a moment to acknowledge the final state
  // before the process (and with it the writer's history) goes away.
  (void)dds_wait_for_acks(state_writer_, DDS_MSECS(500));
  (void)dds_wait_for_acks(diagnostics_writer_, DDS_MSECS(500));
}

}  // namespace moth::hil::dds
