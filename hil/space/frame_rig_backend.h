#pragma once
// The frame-based rig back-ends: the rig's device drivers (drivers/xy_table, drivers/hexa_table,
// drivers/ft, drivers/slave_arm over drivers/canopen) and one SYNC producer per bus, on one
// transport per bus of the rig layout. Two set-ups, the same drivers and frames:
//   `simulated`  in-process: an InProcessBus per bus with plant/devices' RigEmulator (plant/rig's
//                models behind frames) on the other end; the one with ground truth;
//   `can`        SocketCAN, one interface per bus (`moth run --can IF,...` in the rig's bus
//                order), `moth devsim` or the real rig on the other end.
//
// One back-end call per cycle, write(), in this order (hil/space/README.md, "Timing"):
//   1. drain the answers to the previous SYNC (stepped over SocketCAN: wait, bounded, until all
//      are in; a timeout is a fault) and decode them into the measurement read() gives;
//   2. SYNC on every bus;
//   3. this cycle's commands: the tables' RPDOs, the arm's command;
//   4. in-process only: the emulated rig latches the commands sent before this SYNC (the
//      previous cycle's), steps its physics one period and queues its answers.
// A command sent in cycle k is latched at SYNC k+1 and answered in k+2: the 2-period latency
// the tables' model carried as transport_delay_s before, now made by the frames.
//
// configure() brings the drives up by NMT/SDO/CiA 402 through a frame pump (the emulated rig's
// own pump in-process, poll() on SocketCAN) and starts the F/T sensor's stream. Everything after
// configure() is allocation-free.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/can/transport.h"
#include "drivers/canopen/frame_pump.h"
#include "drivers/canopen/sync.h"
#include "drivers/ft/ft_driver.h"
#include "drivers/hexa_table/hexa_table.h"
#include "drivers/slave_arm/arm_driver.h"
#include "drivers/xy_table/xy_table.h"
#include "hil/space/frame_rig_model.h"
#include "hil/space/rig_backend.h"
#include "hil/space/rig_fault.h"
#include "plant/devices/fault_injection.h"

namespace moth::drivers::can {
class InProcessBus;
}

namespace moth::hil {

class FrameRigBackend final : public RigBackend {
 public:
  // `interfaces` empty: in-process with the emulated rig (`simulated`); else one SocketCAN
  // interface per bus of model.layout, in its order (`can`).
  FrameRigBackend(const FrameRigModel& model, const RigParts& parts,
                  std::vector<std::string> interfaces = {});
  ~FrameRigBackend() override;

  [[nodiscard]] const char* name() const noexcept override {
    return interfaces_.empty() ? "simulated" : "can";
  }
  [[nodiscard]] const RigParts& parts() const noexcept override { return parts_; }
  [[nodiscard]] const RigLimits& limits() const noexcept override { return limits_; }
  void configure(const RigBackendSetup& setup) override;
  [[nodiscard]] rt::Status start(const RigCommand& first) noexcept override;
  [[nodiscard]] rt::Status write(const RigCommand& command) noexcept override;
  void read(RigMeasurement& out) const noexcept override { out = measurement_; }
  [[nodiscard]] RigHealth health() const noexcept override;
  [[nodiscard]] const char* fault_reason() const noexcept override { return fault_.text; }
  [[nodiscard]] const RigGroundTruth* ground_truth() const noexcept override {
    return interfaces_.empty() ? &truth_ : nullptr;
  }
  [[nodiscard]] std::vector<std::string> identity() const override;  // rig_identity.cc

  void report(rt::Metrics& metrics) const override;
  // The first fault (kind null while none); see rig_fault.h.
  [[nodiscard]] const RigFaultRecord& fault_record() const noexcept { return record_; }
  // In-process only: faults the emulated rig commits during the run (configure time; the
  // factory reads them from `rig: {inject: [...]}`). Validated in configure().
  void set_injected_faults(std::vector<plant::InjectedFault> faults) {
    injections_ = std::move(faults);
  }

  // For tests and tools: the emulated rig (null on `can`).
  [[nodiscard]] const plant::RigEmulator* emulator() const noexcept { return emulator_.get(); }
  [[nodiscard]] plant::RigEmulator* emulator() noexcept { return emulator_.get(); }  // faults
  [[nodiscard]] std::uint64_t cycles() const noexcept { return cycles_; }

 private:
  class Pump;
  struct Expected {
    std::size_t bus;
    std::uint32_t id;
  };
  std::int64_t now_ns() noexcept;
  [[nodiscard]] bool lock_step() const noexcept {
    return !interfaces_.empty() && clock_ == rt::ClockKind::kStepped;
  }
  void receive_all(std::size_t bus, std::int64_t now_ns) noexcept;
  // Waits (bounded by answer_timeout_s) until every expected answer is seen; the index of the
  // first one still missing at the timeout, or expected_.size().
  std::size_t await_answers(std::int64_t now_ns) noexcept;
  bool drain(std::int64_t now_ns) noexcept;
  void decode(std::int64_t now_ns) noexcept;
  void dispatch(std::size_t bus, const drivers::can::CanFrame& frame, std::int64_t now_ns) noexcept;
  void send(std::size_t bus, std::span<const drivers::can::CanFrame> frames) noexcept;
  void fault(const char* part, const char* reason) noexcept;
  // The first fault's kind and where (rig_fault.h); later ones are only counted in the text.
  void record(const char* kind, const char* part, const char* device, int node, int bus,
              std::int64_t detectable_cycle = -1) noexcept;
  void record_axis_fault(const char* part, int axis) noexcept;  // 0-1 X-Y, 2-7 HEXA
  void record_ft_fault() noexcept;
  void record_arm_fault() noexcept;
  // A bus that cannot carry commands (bus-off, nothing answers): the parts on it are off.
  void mark_bus_dead(std::size_t bus) noexcept;
  void check_buses() noexcept;  // bus-off and silence, after the drain
  // Stepped over SocketCAN, the bounded wait ran out with expected_[first] missing: no answer
  // at all (the buses without one are dead) or a missing TPDO (not waited for again).
  void classify_timeout(std::size_t first) noexcept;
  [[nodiscard]] drivers::CspAxis& axis(int i) noexcept;

  FrameRigModel model_;
  RigParts parts_;
  std::vector<std::string> interfaces_;
  RigLimits limits_;
  RigGroundTruth truth_;
  double period_s_ = 0.001;
  rt::ClockKind clock_ = rt::ClockKind::kStepped;

  std::vector<std::unique_ptr<drivers::can::InProcessBus>> in_process_;
  std::vector<std::unique_ptr<drivers::can::Transport>> socketcan_;
  std::vector<drivers::can::Transport*> host_;  // per bus
  std::vector<drivers::canopen::SyncProducer> sync_;
  std::unique_ptr<plant::RigEmulator> emulator_;
  std::unique_ptr<drivers::canopen::FramePump> pump_;

  std::unique_ptr<drivers::XyTable> xy_;
  std::unique_ptr<drivers::HexaTable> hexa_;
  drivers::ft::FtDriver ft_;
  drivers::slave_arm::ArmDriver arm_;
  std::size_t xy_bus_ = 0;
  std::vector<bool> hexa_bus_;  // per bus: carries a HEXA crank
  std::array<std::size_t, drivers::kHexaArms> hexa_axis_bus_{};
  std::size_t ft_bus_ = 0;
  std::size_t arm_bus_ = 0;
  std::vector<Expected> expected_;  // the answers to every SYNC: the drives', then F/T, arm
  std::vector<bool> seen_;
  std::size_t drive_answers_ = 0;      // expected_[0, drive_answers_): the drives' TPDOs
  std::size_t arm_answer_ = SIZE_MAX;  // expected_[arm_answer_]: the arm's state (if any)
  bool feed_devices_ = true;           // false (configure): F/T and arm frames counted, not decoded
  std::vector<std::uint64_t> bringup_answers_;  // per expected_ entry, during configure()

  std::int64_t sim_now_ns_ = 0;  // in-process time (the pump's, then one period per cycle)
  std::uint64_t cycles_ = 0;
  std::uint8_t previous_sync_ = 0;  // the counter the answers drained now reply to
  RigMeasurement measurement_;
  control::Pose6 previous_pose_{control::Pose6::Zero()};
  bool tables_off_ = false;
  bool arm_off_ = false;
  rt::FaultText fault_;

  // Fault detection and its record (rig_fault.h): per bus, whether it has answers to wait for,
  // how many cycles in a row none came, and whether it is dead (bus-off or silent).
  static constexpr int kNoAnswerCycles = 3;
  RigFaultRecord record_;
  std::array<const drivers::rig::NodeSpec*, 2 + drivers::kHexaArms> axis_nodes_{};
  const drivers::rig::NodeSpec* arm_node_ = nullptr;
  std::vector<std::uint8_t> bus_expected_;
  std::vector<std::uint8_t> bus_answered_;  // this cycle
  std::vector<int> silent_cycles_;
  std::vector<std::uint8_t> bus_dead_;
  std::vector<std::uint8_t> given_up_;  // expected answers no longer waited for (stepped wait)
  bool xy_dead_ = false;                // the X-Y table's bus is dead: hold frames, nothing else
  bool hexa_dead_ = false;              // one of the HEXA's buses is dead: all six cranks hold
  std::int64_t run_start_ns_ = 0;
  std::vector<plant::InjectedFault> injections_;
  std::size_t injections_seen_ = 0;
  std::int64_t injected_cycle_ = -1;
};

}  // namespace moth::hil
