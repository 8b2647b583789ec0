#pragma once
// What stands for the rig's hardware behind the rig interface (rig_interface.h): a back-end.
// One back-end serves one scenario; the factory (rig_backend_factory.h) makes it from the
// scenario's `rig:` key. The rig interface calls, from the cycle thread:
//   start(first)     once: the tables at rest at the first command, the arm holding the grip there
//   write(command)   every cycle: this cycle's commands (see "Timing")
//   read(out)        every cycle, right after write(): the latest measurement
//   health()         after each write: which parts are off (their drives faulted), and why
// and, at configure time, configure(setup) and the optional ground_truth().
//
// Timing. The rig interface takes a measurement in the same cycle as it writes the command, at
// its place in the task order. What the measurement answers depends on the back-end, and the
// control side needs only that it is fresh and periodic:
//   direct            write() advances the physics by one period with the command held for
//                     the end of that period; read() gives the state at the period's end, with
//                     the servo model's own transport delay only.
//   frame back-ends   write() encodes the commands (RPDOs) sent at the end of cycle k; the
//   (simulated, can)  devices latch them at SYNC k+1 and answer; those answers are drained at
//                     the head of cycle k+2 and read() gives them there. A command therefore
//                     shows in the measurement two cycles later: the same 2 periods, now made by
//                     the frames (so those back-ends use no transport delay in a device model).
// Every call after configure() is on the cycle thread: no allocation, lock, log or block (a
// frame back-end's bounded stepped-mode wait for answers is the one exception, rt/README.md).
#include <cstdint>
#include <string>
#include <vector>

#include "control/math/vector6.h"
#include "rt/core/executive_config.h"
#include "rt/core/metrics.h"
#include "rt/core/status.h"

namespace moth::hil {

// Which devices a scenario drives. The tables (X-Y + HEXA) always; the slave arm with its grip
// and F/T sensor only in the teleoperation scenarios.
struct RigParts {
  bool slave_arm{false};
};

// The commands of one cycle. Poses and rates of the tables as TableChannel has them (rig frame,
// [x y z roll pitch yaw]); the arm's twist in the world frame W.
struct RigCommand {
  control::Pose6 table_pose_in_rig{control::Pose6::Zero()};  // wanted at the end of the period
  control::PoseRate6 table_rate_in_rig{control::PoseRate6::Zero()};
  control::Twist6 arm_velocity_W_mps{control::Twist6::Zero()};  // v_s,c
};

// One measurement of the rig. The F/T wrench is in the sensor's own frame S, as the sensor
// reports it; the rig interface turns it into W.
struct RigMeasurement {
  control::Pose6 table_pose_in_rig{control::Pose6::Zero()};
  control::PoseRate6 table_rate_in_rig{control::PoseRate6::Zero()};
  control::Pose6 arm_pose_W{control::Pose6::Zero()};            // x_s
  control::Twist6 arm_velocity_W_mps{control::Twist6::Zero()};  // v_s
  control::Wrench6 wrench_S_N{control::Wrench6::Zero()};        // [N; Nm], sensor frame
};

// A part that is off has faulted drives: it takes no more commands, and the safe stop has
// nothing left to bring to rest there. The reason is the back-end's fault_reason().
struct RigHealth {
  bool tables_off{};
  bool arm_off{};
};

// What the rig can do, known at configure time from any back-end (the simulated model, the
// drives' configuration): scenarios check their excitation against it.
struct RigLimits {
  control::PoseRate6 table_max_rate_in_rig{control::PoseRate6::Zero()};  // per pose axis
};

// The simulator's ground truth, which no real rig can give: only simulated back-ends offer it.
// A metric that compares with it needs it (rig_backend_factory.h, require_ground_truth).
struct RigGroundTruth {
  double xy_delay_s{};    // the X-Y table's low-frequency response delay (x, y)
  double hexa_delay_s{};  // the HEXA's (z, roll, pitch, yaw)
  // The wrench the F/T sensor carries, world frame, before the sensor's errors; updated by
  // every write().
  control::Wrench6 grip_wrench_W_N{control::Wrench6::Zero()};
};

struct RigBackendSetup {
  double period_s{0.001};
  rt::ClockKind clock{rt::ClockKind::kStepped};
  control::Pose6 table_home_in_rig{control::Pose6::Zero()};  // where the tables are at configure
};

class RigBackend {
 public:
  virtual ~RigBackend() = default;

  [[nodiscard]] virtual const char* name() const noexcept = 0;  // the `rig.backend` value
  [[nodiscard]] virtual const RigParts& parts() const noexcept = 0;
  [[nodiscard]] virtual const RigLimits& limits() const noexcept = 0;

  // Non-RT: sizes everything, brings the devices up at the home pose. Throws with a clear
  // message when the rig cannot be brought up.
  virtual void configure(const RigBackendSetup& setup) = 0;
  // RT, first cycle: at rest at `first` (a back-end that cannot move there at once faults).
  [[nodiscard]] virtual rt::Status start(const RigCommand& first) noexcept = 0;
  // RT: this cycle's commands. Every part that is not off takes its command, whatever another
  // part does; kFault when a part faulted (health() says which, fault_reason() why).
  [[nodiscard]] virtual rt::Status write(const RigCommand& command) noexcept = 0;
  // RT: the latest measurement (see "Timing" above). Parts not in parts() are left untouched.
  virtual void read(RigMeasurement& out) const noexcept = 0;
  [[nodiscard]] virtual RigHealth health() const noexcept = 0;
  [[nodiscard]] virtual const char* fault_reason() const noexcept = 0;

  // Non-RT: what the tables' response depends on, one "key=value" per entry (rig_identity.h;
  // the calibration records it with the delay it identifies). Empty: the back-end says nothing.
  [[nodiscard]] virtual std::vector<std::string> identity() const { return {}; }

  // Non-RT, after the run: what the back-end knows about its first fault, as summary.json's
  // "fault" (Metrics::set_fault_kind and fields: kind, part, node, bus, cycles).
  virtual void report(rt::Metrics& /*metrics*/) const {}

  // Null unless the back-end is a simulator. The pointer is stable from construction on.
  [[nodiscard]] virtual const RigGroundTruth* ground_truth() const noexcept { return nullptr; }
};

}  // namespace moth::hil
