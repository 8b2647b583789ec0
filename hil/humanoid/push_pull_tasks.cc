#include "hil/humanoid/push_pull_tasks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "control/rbd/urdf_loader.h"
#include "rt/core/cycle_stats.h"

namespace moth::hil {
namespace {

namespace hum = control::humanoid;
namespace ode = plant::ode;

constexpr const char* kAxes[3] = {"x", "y", "z"};
// A centre of pressure this close to its sole's edge counts as "at the edge": the foot is
// rolling over it (ODE's contacts sit at the box's corners, so a tipping foot reads 0).
constexpr double kSoleEdgeBand_m = 0.005;

void merge(rt::HistogramSnapshot& into, const rt::LogHistogram& from) {
  rt::HistogramSnapshot s;
  from.snapshot(s);
  if (s.count == 0) return;
  for (std::size_t i = 0; i < into.counts.size(); ++i) into.counts[i] += s.counts[i];
  into.min_ns = into.count == 0 ? s.min_ns : std::min(into.min_ns, s.min_ns);
  into.max_ns = into.count == 0 ? s.max_ns : std::max(into.max_ns, s.max_ns);
  into.count += s.count;
  into.sum_ns += s.sum_ns;
}

double planar_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).head<2>().norm();
}

}  // namespace

void StepTimer::report(const std::string& name, rt::Metrics& metrics) const {
  const rt::StatsSummary s = rt::summarize(histogram_);
  metrics.set("task_" + name + "_us_p50", s.p50_ns * 1e-3);
  metrics.set("task_" + name + "_us_p99", s.p99_ns * 1e-3);
  metrics.set("task_" + name + "_us_p999", s.p999_ns * 1e-3);
  metrics.set("task_" + name + "_us_max", s.max_ns * 1e-3);
}

// ---------------------------------------------------------------- generator
GeneratorTask::GeneratorTask(PushPullShared& shared, std::size_t robot)
    : shared_(shared),
      robot_(robot),
      name_("generator_" + shared.model.robots[robot].name),
      data_(shared.generators[robot]),
      in_(shared.generators[robot]) {}

void GeneratorTask::record_qps(const hum::DumpSchedule& schedule) {
  hum::GeneratorModel& model = shared_.generators[robot_];
  if (model.config.kind == hum::GeneratorKind::kPd) {
    throw std::invalid_argument(name_ + ": the PD generator solves no QP to dump");
  }
  if (schedule.capacity <= 0) throw std::invalid_argument(name_ + ": dump capacity must be > 0");
  model.config.dump = schedule;
  hum::reserve_qp_recording(model, data_);
}

std::size_t GeneratorTask::write_qps(const std::string& path, const std::string& comment) const {
  return hum::write_recorded_qps(shared_.generators[robot_], data_, path, comment);
}

void GeneratorTask::configure(rt::TaskSetup& setup) {
  // With the plant on the hardware thread a reference acts one period later (README.md): eq.
  // 4.14's window is then taken where the joint will be (GeneratorConfig::command_latency_s).
  const double latency_s = setup.concurrent_hardware ? setup.period_s : 0.0;
  shared_.generators[robot_].config.command_latency_s = latency_s;
  if (shadow_) shadow_->model.config.command_latency_s = latency_s;
  const hum::GeneratorModel& model = shared_.generators[robot_];
  RobotChannel& ch = *shared_.channels[robot_];
  const std::string p = shared_.model.robots[robot_].name + "_";
  const auto& joints = shared_.world->rbd_model(robot_).joint_name;
  for (int j = 0; j < model.n; ++j) {
    tau_n_.push_back(setup.signals.add(p + "tau_n_" + joints[static_cast<std::size_t>(j)]));
  }
  const char* feet[2] = {"r_foot", "l_foot"};
  for (int f = 0; f < 2; ++f) {
    cond_measured_[static_cast<std::size_t>(f)] = setup.signals.add(p + "cond_" + feet[f] + "_N");
    cond_estimated_[static_cast<std::size_t>(f)] =
        setup.signals.add(p + "cond_est_" + feet[f] + "_N");
    for (int a = 0; a < 3; ++a) {
      foot_estimate_[static_cast<std::size_t>(3 * f + a)] =
          setup.signals.add(p + "f_est_" + feet[f] + "_" + kAxes[a] + "_N");
    }
    const std::size_t c = static_cast<std::size_t>(3 * f);
    cop_[c] = setup.signals.add(p + "cop_" + feet[f] + "_x_m");
    cop_[c + 1] = setup.signals.add(p + "cop_" + feet[f] + "_y_m");
    cop_[c + 2] = setup.signals.add(p + "cop_edge_margin_" + feet[f] + "_m");
  }
  status_ = setup.signals.add(p + "qp_status");
  iterations_ = setup.signals.add(p + "qp_iterations");
  step_us_ = setup.signals.add(p + "generator_us");
  settle_world(shared_, setup.period_s);
  // One step on the settled sensors sizes whatever the first (cold) cycle sizes and starts the
  // generator (its posture phi_0 is the settled one). Its reference then continues from the
  // servo reference the plant holds (q0), not from the measured phi: a P servo holds the robot
  // up only with phi_ref - phi = tau_hold / P, so starting phi_ref at the sagged phi would drop
  // every holding torque at the first cycle (the robot slumped, f_z fell to 80 N per foot).
  hum::step(model, data_, ch.sensors, ch.out);
  data_.phi_ref = shared_.world->robot_data(robot_).phi_ref_rad;
  data_.phi_dot_ref.setZero();
  if (shadow_) {
    hum::step(shadow_->model, shadow_->data, ch.sensors, shadow_->out);
    shadow_->data.phi_ref = data_.phi_ref;
    shadow_->data.phi_dot_ref.setZero();
    shadow_->failures_before_run = shadow_->out.failures;
  }
  ch.failures_before_run = ch.out.failures;
  ch.relaxed_before_run = ch.out.relaxed_count;
}

rt::Status GeneratorTask::step(const rt::CycleTime& /*time*/) noexcept {
  const hum::GeneratorModel& model = shared_.generators[robot_];
  RobotChannel& ch = *shared_.channels[robot_];
  ch.timer.begin();
  in_.q = ch.sensors.q;
  in_.v = ch.sensors.v;
  if (shared_.model.robots[robot_].velocity_from_reference) in_.v.tail(model.n) = data_.phi_dot_ref;
  in_.foot_wrench_sole = ch.sensors.foot_wrench_sole;
  in_.hand_wrench_W = ch.sensors.hand_wrench_W;
  hum::step(model, data_, in_, ch.out);
  *step_us_ = static_cast<double>(ch.timer.end()) * 1e-3;
  if (shadow_) {
    if (shared_.model.robots[robot_].velocity_from_reference) {
      in_.v.tail(model.n) = shadow_->data.phi_dot_ref;
    }
    shadow_->timer.begin();
    hum::step(shadow_->model, shadow_->data, in_, shadow_->out);
    (void)shadow_->timer.end();
  }
  if (!ch.out.phi_ref.allFinite()) {
    fault_.set("the generator's phi_ref is not finite");
    return rt::Status::kFault;
  }
  ch.phi_ref = ch.out.phi_ref;
  ch.phi_ref_written = true;
  for (int j = 0; j < model.n; ++j) *tau_n_[static_cast<std::size_t>(j)] = ch.out.tau_n(j);
  for (std::size_t f = 0; f < 2; ++f) {
    *cond_measured_[f] = ch.out.cond_measured_N[f];
    *cond_estimated_[f] = ch.out.cond_estimated_N[f];
    for (int a = 0; a < 3; ++a)
      *foot_estimate_[3 * f + static_cast<std::size_t>(a)] = ch.out.foot_force_estimate_N[f](a);
    *cop_[3 * f] = ch.out.cop_sole_m[f].x();
    *cop_[3 * f + 1] = ch.out.cop_sole_m[f].y();
    *cop_[3 * f + 2] = ch.out.cop_edge_margin_m[f];
  }
  *status_ = static_cast<double>(ch.out.status);
  *iterations_ = ch.out.iterations;
  return rt::Status::kOk;
}

void GeneratorTask::report(rt::Metrics& metrics) const {
  shared_.channels[robot_]->timer.report(name_, metrics);
  if (shadow_) {
    shadow_->timer.report(name_ + "_shadow", metrics);
    metrics.set(name_ + "_shadow_failures",
                static_cast<double>(shadow_->out.failures - shadow_->failures_before_run));
  }
}

void GeneratorTask::add_shadow(hum::GeneratorKind kind) {
  hum::GeneratorConfig config = shared_.generators[robot_].config;
  config.kind = kind;
  shadow_ = std::make_unique<Shadow>(hum::make_generator_model(
      control::rbd::load_urdf_file(shared_.model.world.robots[robot_].urdf_path), config));
}

// ---------------------------------------------------------------- plant
void PlantTask::configure(rt::TaskSetup& setup) {
  dt_s_ = setup.period_s;
  ode::PushPullWorld& world = *shared_.world;
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    const std::string p = shared_.model.robots[r].name + "_";
    const auto& joints = world.rbd_model(r).joint_name;
    RobotSignals s;
    for (const std::string& j : joints) s.q.push_back(setup.signals.add(p + "q_" + j + "_rad"));
    for (const std::string& j : joints) {
      s.qd.push_back(setup.signals.add(p + "qd_" + j + "_radps"));
    }
    for (const std::string& j : joints) s.tau.push_back(setup.signals.add(p + "tau_" + j + "_Nm"));
    for (const std::string& j : joints) {
      s.phi_ref.push_back(setup.signals.add(p + "phi_ref_" + j + "_rad"));
    }
    for (const std::string& j : joints)
      s.tau_norm.push_back(setup.signals.add(p + "tau_norm_" + j));
    const char* parts[4] = {"r_hand", "l_hand", "r_foot", "l_foot"};
    for (std::size_t k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) {
        s.wrenches[6 * k + static_cast<std::size_t>(a)] =
            setup.signals.add(p + "f_" + parts[k] + "_" + kAxes[a] + "_N");
      }
      for (int a = 0; a < 3; ++a) {
        s.wrenches[6 * k + 3 + static_cast<std::size_t>(a)] =
            setup.signals.add(p + "m_" + parts[k] + "_" + kAxes[a] + "_Nm");
      }
    }
    const char* frames[4] = {"r_hand", "l_hand", "r_sole", "l_sole"};
    for (std::size_t k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) {
        s.positions[3 * k + static_cast<std::size_t>(a)] =
            setup.signals.add(p + "p_" + frames[k] + "_" + kAxes[a] + "_m");
      }
    }
    for (int a = 0; a < 3; ++a) {
      s.base[static_cast<std::size_t>(a)] = setup.signals.add(p + "p_base_" + kAxes[a] + "_m");
    }
    signals_.push_back(std::move(s));
    RobotIo io;
    io.phi_ref = Eigen::VectorXd::Zero(shared_.channels[r]->phi_ref.size());  // copied as is
    io_.push_back(std::move(io));
  }
  const char* object[7] = {"object_x_m",      "object_y_m",       "object_z_m",
                           "object_roll_rad", "object_pitch_rad", "object_yaw_rad",
                           "object_tilt_rad"};
  for (std::size_t i = 0; i < 7; ++i) object_[i] = setup.signals.add(object[i]);
  step_us_ = setup.signals.add("plant_us");
  settle_world(shared_, dt_s_);
  log();
}

void settle_world(PushPullShared& shared, double dt_s) {
  if (shared.settled) return;
  // ODE sizes its step and contact arenas in the first steps (plant/ode/README.md), so after
  // this the cycle's steps allocate nothing. QuickStep shuffles its constraint rows with ODE's
  // process-wide random generator; seeding it here makes two stepped runs in one process
  // (tests, moth bench) identical, as stepped runs must be (rt/README.md).
  dRandSetSeed(0);
  ode::PushPullWorld& world = *shared.world;
  const int settle_steps =
      std::max(30, static_cast<int>(std::lround(shared.model.settle_s / dt_s)));
  for (int k = 0; k < settle_steps; ++k) world.step(dt_s);
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    latch_sensors(world.robot_data(r), shared.channels[r]->sensors);
  }
  shared.published.robots.resize(world.robot_count());
  publish_snapshot(world, shared.published);
  shared.settled = true;
}

void publish_snapshot(const ode::PushPullWorld& world, PlantSnapshot& out) noexcept {
  for (std::size_t r = 0; r < world.robot_count() && r < out.robots.size(); ++r) {
    const ode::RobotData& d = world.robot_data(r);
    out.robots[r].soles = {d.right_foot.sole.p_W, d.left_foot.sole.p_W};
    out.robots[r].hands = {d.grasps[0].hand.p_W, d.grasps[1].hand.p_W};
  }
  out.object_p_W = world.object_data().pose.p_W;
  out.object_tilt_rad = world.object_data().tilt_rad;
}

void latch_sensors(const ode::RobotData& d, hum::GeneratorIn& in) noexcept {
  const auto n = d.q_rad.size();
  in.q.head<3>() = d.base.p_W;
  in.q.segment<4>(3) = d.base.quat_W.coeffs();  // x y z w, rbd's order
  in.q.tail(n) = d.q_rad;
  in.v.head<3>() = d.v_base_W;
  in.v.segment<3>(3) = d.w_base_W;
  in.v.tail(n) = d.qdot_radps;
  const ode::FootData* feet[2] = {&d.right_foot, &d.left_foot};  // generator order
  for (std::size_t f = 0; f < 2; ++f) {
    in.foot_wrench_sole[f].head<3>() = feet[f]->wrench_sole.force_N;
    in.foot_wrench_sole[f].tail<3>() = feet[f]->wrench_sole.moment_Nm;
  }
  for (std::size_t h = 0; h < 2 && h < d.grasps.size(); ++h) {
    in.hand_wrench_W[h].head<3>() = d.grasps[h].wrench_W.force_N;
    in.hand_wrench_W[h].tail<3>() = d.grasps[h].wrench_W.moment_Nm;
  }
}

void PlantTask::latch() noexcept {
  const ode::PushPullWorld& world = *shared_.world;
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    latch_sensors(world.robot_data(r), shared_.channels[r]->sensors);
  }
}

void PlantTask::log() noexcept {
  const ode::PushPullWorld& world = *shared_.world;
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    const ode::RobotData& d = world.robot_data(r);
    RobotSignals& s = signals_[r];
    for (std::size_t j = 0; j < s.q.size(); ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      *s.q[j] = d.q_rad(i);
      *s.qd[j] = d.qdot_radps(i);
      *s.tau[j] = d.tau_Nm(i);
      *s.phi_ref[j] = d.phi_ref_rad(i);
    }
    const ode::Wrench* w[4] = {&d.grasps[0].wrench_W, &d.grasps[1].wrench_W,
                               &d.right_foot.wrench_sole, &d.left_foot.wrench_sole};
    const Eigen::Vector3d* p[4] = {&d.grasps[0].hand.p_W, &d.grasps[1].hand.p_W,
                                   &d.right_foot.sole.p_W, &d.left_foot.sole.p_W};
    for (std::size_t k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) {
        const auto ua = static_cast<std::size_t>(a);
        *s.wrenches[6 * k + ua] = w[k]->force_N(a);
        *s.wrenches[6 * k + 3 + ua] = w[k]->moment_Nm(a);
        *s.positions[3 * k + ua] = (*p[k])(a);
      }
    }
    for (int a = 0; a < 3; ++a) *s.base[static_cast<std::size_t>(a)] = d.base.p_W(a);
  }
  const ode::ObjectData& o = world.object_data();
  for (int a = 0; a < 3; ++a) *object_[static_cast<std::size_t>(a)] = o.pose.p_W(a);
  // Roll-pitch-yaw (Z-Y-X) of the object, small angles in these scenarios.
  const Eigen::Matrix3d R = o.pose.quat_W.toRotationMatrix();
  *object_[3] = std::atan2(R(2, 1), R(2, 2));
  *object_[4] = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  *object_[5] = std::atan2(R(1, 0), R(0, 0));
  *object_[6] = o.tilt_rad;
}

void PlantTask::prepare_thread() { ode::ensure_ode_initialized(); }

void PlantTask::before_step(const rt::CycleTime& /*time*/) noexcept {
  for (std::size_t r = 0; r < io_.size(); ++r) {
    const RobotChannel& ch = *shared_.channels[r];
    io_[r].phi_ref_written = ch.phi_ref_written;
    if (ch.phi_ref_written) io_[r].phi_ref = ch.phi_ref;
  }
}

void PlantTask::after_step(const rt::CycleTime& /*time*/) noexcept {
  latch();
  PlantSnapshot& out = shared_.published;
  publish_snapshot(*shared_.world, out);
  for (std::size_t r = 0; r < io_.size() && r < out.robots.size(); ++r) {
    out.robots[r].norm_torque_max = io_[r].norm_torque_max;
    out.robots[r].norm_torque_mean = io_[r].norm_torque_mean;
  }
  ++out.steps;
}

rt::Status PlantTask::step(const rt::CycleTime& /*time*/) noexcept {
  ode::PushPullWorld& world = *shared_.world;
  shared_.plant_timer.begin();
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    RobotIo& io = io_[r];
    if (io.phi_ref_written) world.set_joint_reference(r, io.phi_ref);
    const ode::JointServo& servo = world.servo(r);
    const ode::RobotData& d = world.robot_data(r);
    double max = 0.0, sum = 0.0;
    const auto n = d.q_rad.size();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double demand =
          servo.gain_Nm_per_rad(j) * (d.phi_ref_rad(j) - d.q_rad(j)) / servo.tau_max_Nm(j);
      *signals_[r].tau_norm[static_cast<std::size_t>(j)] = demand;
      max = std::max(max, std::abs(demand));
      sum += std::abs(demand);
    }
    io.norm_torque_max = max;
    io.norm_torque_mean = n > 0 ? sum / static_cast<double>(n) : 0.0;
  }
  world.step(dt_s_);
  log();
  *step_us_ = static_cast<double>(shared_.plant_timer.end()) * 1e-3;
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    if (!world.robot_data(r).q_rad.allFinite()) {
      fault_.set("the ODE world diverged (a joint angle is not finite)");
      return rt::Status::kFault;
    }
  }
  return rt::Status::kOk;
}

void PlantTask::report(rt::Metrics& metrics) const { shared_.plant_timer.report("plant", metrics); }

// ---------------------------------------------------------------- metrics
void PushPullMetricsTask::configure(rt::TaskSetup& setup) {
  period_s_ = setup.period_s;
  robots_.resize(shared_.world->robot_count());
  control_us_ = setup.signals.add("control_cycle_us");
}

rt::Status PushPullMetricsTask::start(const rt::CycleTime& /*time*/) noexcept {
  const PlantSnapshot& plant = shared_.published;
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    robots_[r].sole0 = plant.robots[r].soles;
    robots_[r].hand0 = plant.robots[r].hands;
  }
  object0_ = plant.object_p_W;
  object_tilt0_ = plant.object_tilt_rad;
  wall0_ = std::chrono::steady_clock::now();
  return rt::Status::kOk;
}

rt::Status PushPullMetricsTask::step(const rt::CycleTime& /*time*/) noexcept {
  std::int64_t control_ns = 0;
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    const RobotChannel& ch = *shared_.channels[r];
    PerRobot& m = robots_[r];
    control_ns += ch.timer.last_ns();
    bool at_edge = false;
    for (std::size_t f = 0; f < 2; ++f) {
      m.min_cond_N = std::min(m.min_cond_N, ch.out.cond_measured_N[f]);
      m.min_cond_estimated_N = std::min(m.min_cond_estimated_N, ch.out.cond_estimated_N[f]);
      const double margin = ch.out.cop_edge_margin_m[f];
      if (std::isnan(margin)) continue;  // unloaded, or no rectangle
      m.cop_known = true;
      m.min_cop_margin_m = std::min(m.min_cop_margin_m, margin);
      at_edge = at_edge || margin < kSoleEdgeBand_m;
    }
    if (at_edge) ++m.edge_cycles;
  }
  observe_plant();
  ++cycles_;
  control_cycle_.record(control_ns);
  *control_us_ = static_cast<double>(control_ns) * 1e-3;
  wall_last_ = std::chrono::steady_clock::now();
  return rt::Status::kOk;
}

void PushPullMetricsTask::stop(const rt::CycleTime& /*time*/) noexcept { observe_plant(); }

void PushPullMetricsTask::observe_plant() noexcept {
  const PlantSnapshot& plant = shared_.published;
  if (plant.steps == plant_seen_) return;
  plant_seen_ = plant.steps;
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    const PlantSnapshot::Robot& d = plant.robots[r];
    PerRobot& m = robots_[r];
    for (std::size_t f = 0; f < 2; ++f) {
      m.max_slip_m = std::max(m.max_slip_m, planar_distance(d.soles[f], m.sole0[f]));
    }
    m.hand_travel_m =
        0.5 * (planar_distance(d.hands[0], m.hand0[0]) + planar_distance(d.hands[1], m.hand0[1]));
    m.sum_norm_torque += d.norm_torque_mean;
    m.max_norm_torque = std::max(m.max_norm_torque, d.norm_torque_max);
  }
  max_tilt_rad_ = std::max(max_tilt_rad_, std::abs(plant.object_tilt_rad - object_tilt0_));
  transported_m_ = planar_distance(plant.object_p_W, object0_);
}

void PushPullMetricsTask::report(rt::Metrics& metrics) const {
  metrics.set("object_transported_m", transported_m_);
  metrics.set("object_max_tilt_rad", max_tilt_rad_);
  double max_norm = 0.0;
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    const PerRobot& m = robots_[r];
    const std::string role = role_name(shared_.model.robots[r].role);
    metrics.set(role + "_foot_slip_m", m.max_slip_m);
    metrics.set("min_cond_" + role + "_N", m.min_cond_N);
    metrics.set("min_cond_estimated_" + role + "_N", m.min_cond_estimated_N);
    metrics.set("avg_norm_torque_" + role,
                plant_seen_ > 0 ? m.sum_norm_torque / static_cast<double>(plant_seen_) : 0.0);
    metrics.set("max_abs_norm_torque_" + role, m.max_norm_torque);
    metrics.set("hand_travel_" + role + "_m", m.hand_travel_m);
    if (m.cop_known) {
      metrics.set("min_cop_edge_margin_" + role + "_m", m.min_cop_margin_m);
      metrics.set("sole_edge_time_" + role + "_s", static_cast<double>(m.edge_cycles) * period_s_);
    }
    max_norm = std::max(max_norm, m.max_norm_torque);
  }
  metrics.set("max_abs_norm_torque", max_norm);
  // Whether the run could have started its object standing, next to what it did (absent when
  // not finite: no tipping figures, or no lift enough).
  const PushPullStatics& statics = shared_.statics;
  const auto set_finite = [&metrics](const std::string& key, double value) {
    if (std::isfinite(value)) metrics.set(key, value);
  };
  set_finite("statics_breakaway_force_N", statics.breakaway_force_N);
  set_finite("statics_feet_friction_N", statics.feet_friction_N);
  set_finite("statics_lift_for_friction_N", statics.lift_for_friction_N);
  set_finite("statics_lift_to_stand_N", statics.lift_to_stand_N);
  set_finite("statics_max_object_mass_feet_hold_kg", statics.max_object_mass_feet_hold_kg);
  set_finite("statics_max_object_mass_to_stand_kg", statics.max_object_mass_to_stand_kg);
  for (std::size_t r = 0; r < statics.robots.size(); ++r) {
    set_finite(
        std::string("statics_tipping_force_") + role_name(shared_.model.robots[r].role) + "_N",
        statics.robots[r].tipping_force_N);
    set_finite(std::string("statics_hand_moment_to_stand_") +
                   role_name(shared_.model.robots[r].role) + "_Nm",
               statics.robots[r].hand_moment_to_stand_Nm);
  }
  rt::HistogramSnapshot all;
  std::uint64_t failures = 0;
  std::uint64_t relaxed = 0;
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    const RobotChannel& ch = *shared_.channels[r];
    merge(all, ch.timer.histogram());
    failures += ch.out.failures - ch.failures_before_run;
    relaxed += ch.out.relaxed_count - ch.relaxed_before_run;
  }
  const rt::StatsSummary s = rt::summarize(all);
  metrics.set("qp_solve_us_p50", s.p50_ns * 1e-3);
  metrics.set("qp_solve_us_p99", s.p99_ns * 1e-3);
  metrics.set("qp_failures", static_cast<double>(failures));
  metrics.set("qp_relaxed", static_cast<double>(relaxed));
  const rt::StatsSummary c = rt::summarize(control_cycle_);
  metrics.set("control_cycle_us_p50", c.p50_ns * 1e-3);
  metrics.set("control_cycle_us_p99", c.p99_ns * 1e-3);
  metrics.set("control_cycle_us_p999", c.p999_ns * 1e-3);
  metrics.set("control_cycle_us_max", c.max_ns * 1e-3);
  const double wall_s = std::chrono::duration<double>(wall_last_ - wall0_).count();
  metrics.set("real_time_factor",
              wall_s > 0.0 ? static_cast<double>(cycles_) * period_s_ / wall_s : 0.0);
}

}  // namespace moth::hil
