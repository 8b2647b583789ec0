#pragma once
// The push/pull loop as executive tasks (thesis Figs. 3.3 and 4.3, the simulation loop), in this
// order every cycle:
//   generator_<robot>  reads the sensors the plant latched at the end of the previous cycle,
//                      steps its motion generator, writes phi_ref (one task per robot);
//   plant              the ODE world, standing in for the robots and the object: takes every
//                      phi_ref, steps once, latches the sensors (joints, wrist and foot F/T,
//                      poses) at the end of its step, as a rig latches on SYNC;
//   push_pull_metrics  the scenario's metrics (summary.json) and the control-side cycle time.
// So the generators act on measurements one period old, the plant's transport delay. With the
// executive's concurrent_hardware, the plant steps on the hardware thread beside the generators,
// on the phi_ref they wrote in the previous cycle (one period more, as on a rig whose drives
// latch a command at the next SYNC); it takes them in before_step and publishes its sensors,
// the servo demand and the poses the metrics read in after_step, so no task reads the world
// while it steps.
#include <Eigen/Core>
#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "control/humanoid/generator.h"
#include "hil/humanoid/push_pull_config.h"
#include "hil/humanoid/push_pull_statics.h"
#include "plant/ode/push_pull_world.h"
#include "rt/core/histogram.h"
#include "rt/core/task.h"

namespace moth::hil {

// Compute time of one task's step, in ns (steady clock; no allocation).
class StepTimer {
 public:
  void begin() noexcept { t0_ = std::chrono::steady_clock::now(); }
  std::int64_t end() noexcept {
    last_ns_ =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0_)
            .count();
    histogram_.record(last_ns_);
    return last_ns_;
  }
  [[nodiscard]] std::int64_t last_ns() const noexcept { return last_ns_; }
  [[nodiscard]] const rt::LogHistogram& histogram() const noexcept { return histogram_; }
  // task_<name>_us_{p50,p99,p999,max} (summary.json; moth bench cycle prints them).
  void report(const std::string& name, rt::Metrics& metrics) const;

 private:
  std::chrono::steady_clock::time_point t0_{};
  std::int64_t last_ns_{0};
  rt::LogHistogram histogram_;
};

// What a robot's sensors give its generator: joints, base pose and twist, foot F/T (floor on
// foot, sole axes; right, left) and wrist F/T (object on hand, world axes; grasps r_hand,
// l_hand). Both sides use "force on the robot", so nothing changes sign. No allocation.
void latch_sensors(const plant::ode::RobotData& robot, control::humanoid::GeneratorIn& in) noexcept;

// One robot's wiring between the plant and its generator.
struct RobotChannel {
  explicit RobotChannel(const control::humanoid::GeneratorModel& model)
      : sensors(model), out(model), phi_ref(Eigen::VectorXd::Zero(model.n)) {}
  control::humanoid::GeneratorIn sensors;  // latched by the plant at the end of its step
  control::humanoid::GeneratorOut out;     // the generator's last output (metrics, logs)
  Eigen::VectorXd phi_ref;                 // written by the generator, read by the plant
  bool phi_ref_written{false};             // false: the plant holds q0
  std::uint64_t failures_before_run{0};    // fallback cycles of the configure-time step
  std::uint64_t relaxed_before_run{0};     // relaxed-QP cycles of the configure-time step
  StepTimer timer;                         // the generator's step (the QP included)
};

// What the plant publishes for the metrics each cycle (after its step): the poses the metrics
// read, so that they never read the world while a concurrent step moves it.
struct PlantSnapshot {
  struct Robot {
    std::array<Eigen::Vector3d, 2> soles{};  // right, left (world)
    std::array<Eigen::Vector3d, 2> hands{};  // r_hand, l_hand grasps (world)
    // The servo demand of eq. 4.13 at the step, P (phi_ref - phi) / tau_max over the joints,
    // before the plant's clamp: what the reference clamp of eq. 4.14 bounds.
    double norm_torque_max{0.0};
    double norm_torque_mean{0.0};
  };
  std::vector<Robot> robots;
  Eigen::Vector3d object_p_W{Eigen::Vector3d::Zero()};
  double object_tilt_rad{0.0};
  // Plant steps published so far (0: the settled world). The metrics count each step once,
  // whether it was published in the cycle that ran it (sequential) or the next (concurrent).
  std::uint64_t steps{0};
};

// The metrics' poses from the world as it stands (no allocation; out.robots sized by the caller).
void publish_snapshot(const plant::ode::PushPullWorld& world, PlantSnapshot& out) noexcept;

// What the tasks share (kept alive by Scenario::shared).
struct PushPullShared {
  PushPullScenarioModel model;
  std::unique_ptr<plant::ode::PushPullWorld> world;
  std::vector<control::humanoid::GeneratorModel> generators;  // one per robot, world order
  std::vector<std::unique_ptr<RobotChannel>> channels;
  StepTimer plant_timer;
  PlantSnapshot published;  // written by the plant's after_step (and settle_world)
  bool settled{false};      // settle_world has run (at load; else the first task to configure)
  // The settled world's statics, computed once by the builder at load: its warnings, the
  // statics_* metrics and moth statics all read this.
  PushPullStatics statics;
};

// The robots settled on their soles with phi_ref = q0 for settle_s, the welds taking the hands'
// load, and the sensors latched into every channel. Once: the builder runs it at load (the
// statics warnings need the settled world) and the generators' configure-time step needs settled
// sensors (its phi_0, the hands' grasp pose), so configure calls it too, for worlds built by hand.
void settle_world(PushPullShared& shared, double dt_s);

class GeneratorTask final : public rt::Task {
 public:
  GeneratorTask(PushPullShared& shared, std::size_t robot);
  [[nodiscard]] const char* name() const noexcept override { return name_.c_str(); }
  void configure(rt::TaskSetup& setup) override;
  rt::Status step(const rt::CycleTime& time) noexcept override;
  void report(rt::Metrics& metrics) const override;

  // Benchmarks (moth bench friction): a second generator of `kind`, same config otherwise,
  // stepped after the real one on the same input every cycle and timed on its own; its output
  // drives nothing. Non-RT, before configure().
  void add_shadow(control::humanoid::GeneratorKind kind);

  // QP dumps (moth qp dump): record the exact QP of the cycles `schedule` names (the
  // configure-time step is cycle 0), every status kept, into slots reserved here. Non-RT, before
  // configure(); throws std::invalid_argument for a generator that solves no QP (the PD).
  void record_qps(const control::humanoid::DumpSchedule& schedule);
  // After the run: writes what was recorded as a .qpd file; returns the instance count.
  std::size_t write_qps(const std::string& path, const std::string& comment) const;

 private:
  struct Shadow {
    explicit Shadow(control::humanoid::GeneratorModel m)
        : model(std::move(m)), data(model), out(model) {}
    control::humanoid::GeneratorModel model;
    control::humanoid::GeneratorData data;
    control::humanoid::GeneratorOut out;
    StepTimer timer;
    std::uint64_t failures_before_run{0};
  };
  PushPullShared& shared_;
  std::unique_ptr<Shadow> shadow_;
  std::size_t robot_;
  std::string name_;
  control::humanoid::GeneratorData data_;
  control::humanoid::GeneratorIn in_;  // the latched sensors, with the velocity chosen
  std::vector<double*> tau_n_;
  std::array<double*, 2> cond_measured_{}, cond_estimated_{};
  std::array<double*, 6> foot_estimate_{};
  std::array<double*, 6> cop_{};  // per foot: centre of pressure x, y, edge margin
  double* status_{nullptr};
  double* iterations_{nullptr};
  double* step_us_{nullptr};
};

class PlantTask final : public rt::Task {
 public:
  explicit PlantTask(PushPullShared& shared) : shared_(shared) {}
  [[nodiscard]] const char* name() const noexcept override { return "plant"; }
  [[nodiscard]] bool stands_in_for_hardware() const noexcept override { return true; }
  [[nodiscard]] bool steps_concurrently() const noexcept override { return true; }
  void prepare_thread() override;  // ODE's per-thread data on the thread that steps it
  // Settles the world (model.settle_s with phi_ref = q0) and latches the first sensors.
  void configure(rt::TaskSetup& setup) override;
  void before_step(const rt::CycleTime& time) noexcept override;
  rt::Status step(const rt::CycleTime& time) noexcept override;
  void after_step(const rt::CycleTime& time) noexcept override;
  void report(rt::Metrics& metrics) const override;
  // The world and models it steps, for tools that look at a scenario without running it
  // (moth statics). Non-RT.
  [[nodiscard]] PushPullShared& shared() noexcept { return shared_; }

 private:
  struct RobotSignals {
    std::vector<double*> q, qd, tau, phi_ref;
    std::vector<double*> tau_norm;  // the servo demand of eq. 4.13 over tau_max, before the clamp
    std::array<double*, 24> wrenches{};   // r_hand, l_hand (world), r_foot, l_foot (sole): f, m
    std::array<double*, 12> positions{};  // r_hand, l_hand, r_sole, l_sole: x y z (world)
    std::array<double*, 3> base{};
  };
  // What the step touches apart from the channels: the references taken in by before_step and
  // the servo demand it computes, published by after_step.
  struct RobotIo {
    Eigen::VectorXd phi_ref;
    bool phi_ref_written{false};
    double norm_torque_max{0.0};
    double norm_torque_mean{0.0};
  };
  void latch() noexcept;
  void log() noexcept;

  PushPullShared& shared_;
  std::vector<RobotIo> io_;
  double dt_s_{0.001};
  std::vector<RobotSignals> signals_;
  std::array<double*, 7> object_{};  // x y z, roll pitch yaw, tilt
  double* step_us_{nullptr};
};

class PushPullMetricsTask final : public rt::Task {
 public:
  explicit PushPullMetricsTask(PushPullShared& shared) : shared_(shared) {}
  [[nodiscard]] const char* name() const noexcept override { return "push_pull_metrics"; }
  void configure(rt::TaskSetup& setup) override;
  rt::Status start(const rt::CycleTime& time) noexcept override;
  rt::Status step(const rt::CycleTime& time) noexcept override;
  // Counts the plant's last step, published after the metrics' last step when it is concurrent.
  void stop(const rt::CycleTime& time) noexcept override;
  void report(rt::Metrics& metrics) const override;

 private:
  void observe_plant() noexcept;  // once per published plant step
  struct PerRobot {
    std::array<Eigen::Vector3d, 2> sole0{}, hand0{};
    double max_slip_m{0.0};
    double min_cond_N{1e300};
    double min_cond_estimated_N{1e300};
    double sum_norm_torque{0.0};
    double max_norm_torque{0.0};
    double hand_travel_m{0.0};
    double min_cop_margin_m{1e300};  // over the cycles and the loaded feet
    std::uint64_t edge_cycles{0};    // cycles with a loaded foot's CoP at its sole's edge
    bool cop_known{false};
  };
  PushPullShared& shared_;
  double period_s_{0.001};
  std::vector<PerRobot> robots_;
  Eigen::Vector3d object0_{Eigen::Vector3d::Zero()};
  double object_tilt0_{0.0};
  double max_tilt_rad_{0.0};
  double transported_m_{0.0};
  std::uint64_t cycles_{0};
  // PlantSnapshot::steps at the last observation: the plant publishes one step per cycle and
  // each is observed once, so this is also the count the averages divide by.
  std::uint64_t plant_seen_{0};
  std::chrono::steady_clock::time_point wall0_{}, wall_last_{};
  rt::LogHistogram control_cycle_;  // every task of the cycle but the plant
  double* control_us_{nullptr};
};

}  // namespace moth::hil
