#include "hil/space/frame_rig_backend.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <string_view>

#include "drivers/axis/axis_configure.h"
#include "drivers/can/in_process_bus.h"
#include "drivers/can/socketcan_transport.h"
#include "plant/devices/hexa_pose.h"
#include "plant/rig/servo_response.h"

namespace moth::hil {

namespace can = drivers::can;
namespace canopen = drivers::canopen;

namespace {

constexpr std::int64_t kPumpStepNs = 100'000;  // the emulated rig's time per pump service
constexpr double kStartTolerance = 1e-4;       // m, rad: the first command vs where the tables are

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

// In-process, nothing answers unless the emulated rig is serviced: configure-time waits step it
// and move the simulated time on.
class FrameRigBackend::Pump final : public canopen::FramePump {
 public:
  explicit Pump(FrameRigBackend& backend) : backend_(backend) {}
  std::int64_t now_ns() override { return backend_.sim_now_ns_; }
  void wait_for_frames(can::Transport& /*transport*/, std::int64_t deadline_ns) override {
    for (auto& bus : backend_.in_process_) bus->set_time_ns(backend_.sim_now_ns_);
    backend_.emulator_->service(backend_.sim_now_ns_);
    backend_.sim_now_ns_ =
        std::max(backend_.sim_now_ns_, std::min(deadline_ns, backend_.sim_now_ns_ + kPumpStepNs));
  }

 private:
  FrameRigBackend& backend_;
};

FrameRigBackend::FrameRigBackend(const FrameRigModel& model, const RigParts& parts,
                                 std::vector<std::string> interfaces)
    : model_(model), parts_(parts), interfaces_(std::move(interfaces)) {
  if (!interfaces_.empty() && interfaces_.size() != model_.layout.buses.size()) {
    std::string buses;
    for (const auto& b : model_.layout.buses) buses += (buses.empty() ? "" : ", ") + b.name;
    throw std::invalid_argument("--can: rig '" + model_.layout.name + "' has " +
                                std::to_string(model_.layout.buses.size()) + " buses (" + buses +
                                "), got " + std::to_string(interfaces_.size()) + " interfaces");
  }
  limits_.table_max_rate_in_rig << model_.tables.xy_max_speed_mps,
      model_.tables.hexa_max_speed.tail<4>();
  // The truth: the frames' two periods, then the servo models' own response.
  const double frame_latency_s = 2.0 / model_.layout.rate_hz;
  truth_.xy_delay_s = frame_latency_s + plant::effective_delay_s(model_.tables.xy_response);
  truth_.hexa_delay_s = frame_latency_s + plant::effective_delay_s(model_.tables.hexa_response);
}

FrameRigBackend::~FrameRigBackend() = default;

std::int64_t FrameRigBackend::now_ns() noexcept {
  return interfaces_.empty() ? sim_now_ns_ : monotonic_ns();
}

void FrameRigBackend::configure(const RigBackendSetup& setup) {
  period_s_ = setup.period_s;
  clock_ = setup.clock;
  const std::size_t n = model_.layout.buses.size();
  in_process_.clear();
  socketcan_.clear();
  host_.assign(n, nullptr);
  sync_.assign(n, canopen::SyncProducer{});
  emulator_.reset();
  if (interfaces_.empty()) {
    std::vector<can::Transport*> device_side(n);
    for (std::size_t b = 0; b < n; ++b) {
      can::EndpointConfig endpoint;
      endpoint.fd_frames = model_.layout.buses[b].timing.data_bps > 0;
      endpoint.queue_capacity = 512;
      // The host side takes error frames as a SocketCAN socket does (CAN_RAW_ERR_FILTER).
      can::EndpointConfig host = endpoint;
      host.error_mask = can::default_error_mask();
      in_process_.push_back(std::make_unique<can::InProcessBus>(
          std::vector<can::EndpointConfig>{host, endpoint}, static_cast<std::int32_t>(b + 1)));
      host_[b] = &in_process_.back()->endpoint(0);
      device_side[b] = &in_process_.back()->endpoint(1);
    }
    emulator_ = std::make_unique<plant::RigEmulator>(rig_emulator_model(model_, parts_.slave_arm),
                                                     device_side, period_s_);
    sim_now_ns_ = 1'000'000'000;
    for (auto& bus : in_process_) bus->set_time_ns(sim_now_ns_);
    emulator_->power_on(setup.table_home_in_rig, sim_now_ns_);
    emulator_->set_injected_faults(injections_);
    pump_ = std::make_unique<Pump>(*this);
  } else {
    if (!injections_.empty()) {
      throw std::invalid_argument(
          "rig.inject: only the simulated back-end injects faults; on `can`, give them to "
          "moth devsim --inject KIND@TIME_S[:TARGET]");
    }
    for (std::size_t b = 0; b < n; ++b) {
      can::SocketCanOptions options;
      options.interface = interfaces_[b];
      options.fd_frames = model_.layout.buses[b].timing.data_bps > 0;
      socketcan_.push_back(std::make_unique<can::SocketCanTransport>(options));
      host_[b] = socketcan_.back().get();
    }
    pump_ = std::make_unique<canopen::SocketCanFramePump>();
  }

  xy_ = std::make_unique<drivers::XyTable>(xy_table_model(model_, period_s_));
  hexa_ = std::make_unique<drivers::HexaTable>(hexa_table_model(model_, period_s_));
  const auto xy_nodes = nodes_of(model_.layout, "xy_table.");
  const auto hexa_nodes = nodes_of(model_.layout, "hexa_table.");
  xy_bus_ = xy_nodes[0]->bus;
  if (xy_nodes[1]->bus != xy_bus_) {
    throw std::invalid_argument("rig '" + model_.layout.name +
                                "': the X-Y table's two axes must share a bus");
  }
  hexa_bus_.assign(n, false);
  std::vector<drivers::AxisBus> buses(n);
  for (std::size_t b = 0; b < n; ++b) buses[b] = {host_[b], &sync_[b], {}, {}};
  xy_->add_to(buses[xy_bus_]);
  expected_.clear();
  for (const auto* node : xy_nodes) expected_.push_back({node->bus, 0x180u + node->node_id});
  for (std::size_t i = 0; i < hexa_nodes.size(); ++i) {
    hexa_bus_[hexa_nodes[i]->bus] = true;
    hexa_axis_bus_[i] = hexa_nodes[i]->bus;
    buses[hexa_nodes[i]->bus].axes.push_back(&hexa_->axis(static_cast<int>(i)));
    expected_.push_back({hexa_nodes[i]->bus, 0x180u + hexa_nodes[i]->node_id});
  }
  drive_answers_ = expected_.size();
  arm_answer_ = SIZE_MAX;
  if (parts_.slave_arm) {
    const plant::RigEmulatorModel layout = rig_emulator_model(model_, true);
    drivers::ft::FtDriverConfig ft;
    ft.layout = layout.ft_layout;
    ft_.configure(ft);
    drivers::slave_arm::ArmDriverConfig arm;
    arm.profile = layout.arm_profile;
    arm_.configure(arm);
    ft_bus_ = layout.ft_bus;
    arm_bus_ = layout.arm_bus;
    expected_.push_back({ft_bus_, ft.layout.sample_ids[1]});
    arm_answer_ = expected_.size();
    expected_.push_back({arm_bus_, drivers::slave_arm::state_id(arm.profile)});
    // The stream starts at the bring-up's first SYNC, so the run's first cycles have samples.
    can::CanFrame start;
    ft_.start_command(start);
    canopen::send_or_throw(*host_[ft_bus_], start, "configure: F/T start");
  }
  seen_.assign(expected_.size(), false);
  given_up_.assign(expected_.size(), 0);
  for (std::size_t i = 0; i < 2; ++i) axis_nodes_[i] = xy_nodes[i];
  for (std::size_t i = 0; i < hexa_nodes.size() && i < drivers::kHexaArms; ++i) {
    axis_nodes_[2 + i] = hexa_nodes[i];
  }
  const auto arm_nodes = nodes_of(model_.layout, "slave_arm");
  arm_node_ = arm_nodes.empty() ? nullptr : arm_nodes[0];
  bus_expected_.assign(n, 0);
  for (const Expected& e : expected_) bus_expected_[e.bus] = 1;
  bus_answered_.assign(n, 0);
  silent_cycles_.assign(n, 0);
  bus_dead_.assign(n, 0);
  xy_dead_ = false;
  hexa_dead_ = false;
  record_ = RigFaultRecord{};
  injections_seen_ = 0;
  injected_cycle_ = -1;

  // Until the run, the F/T and arm frames are counted, not decoded (dispatch()).
  bringup_answers_.assign(expected_.size(), 0);
  feed_devices_ = false;
  for (std::size_t b = 0; b < n; ++b) {
    buses[b].other = [this, b](const can::CanFrame& frame) { dispatch(b, frame, now_ns()); };
  }
  drivers::AxisConfigureOptions options;
  options.period_ns = static_cast<std::int64_t>(std::llround(period_s_ * 1e9));
  if (lock_step()) {
    // The answer timeout bounds every wait for a device here too: no configure-time wait may
    // end sooner than a wait in the run.
    const auto timeout_ns = static_cast<std::int64_t>(model_.answer_timeout_s * 1e9);
    options.answer_timeout_ns = timeout_ns;
    options.sdo_timeout_ns = std::max(options.sdo_timeout_ns, timeout_ns);
    options.bringup.step_timeout_ns = std::max(options.bringup.step_timeout_ns, timeout_ns);
  }
  drivers::configure_axes(buses, *pump_, options);
  if (hexa_->arm() != rt::Status::kOk) {
    throw std::runtime_error(std::string("rig: ") + hexa_->fault_reason().text);
  }
  previous_sync_ = sync_[0].last_counter();
  if (lock_step()) {
    // The bring-up waited for the drives' answers to its SYNCs; the F/T samples and the arm's
    // states (counted by dispatch() against the SYNCs sent) may still be on their way.
    // In-process they came within the bring-up, where nothing decodes them: wait for them and
    // leave them undecoded too, so that the run's first cycle drains what it drains in-process
    // (nothing), not a sample of the bring-up that would part the two runs from then on.
    for (std::size_t i = 0; i < expected_.size(); ++i) {
      seen_[i] = i < drive_answers_ || bringup_answers_[i] >= sync_[expected_[i].bus].frames_made();
    }
    const std::size_t missing = await_answers(monotonic_ns());
    if (missing < expected_.size()) {
      const Expected& e = expected_[missing];
      char text[160];
      std::snprintf(text, sizeof text,
                    "rig: id 0x%03X on bus %s answered %llu of the bring-up's %llu SYNCs within "
                    "%.0f ms of its last (a device that did not start or is not on the bus)",
                    e.id, model_.layout.buses[e.bus].name.c_str(),
                    static_cast<unsigned long long>(bringup_answers_[missing]),
                    static_cast<unsigned long long>(sync_[e.bus].frames_made()),
                    model_.answer_timeout_s * 1e3);
      throw std::runtime_error(text);
    }
  }

  feed_devices_ = true;

  // The measurement before the first cycle: where the armed drives are.
  const double x = xy_->axis(0).to_position(*xy_->axis(0).actual_counts());
  const double y = xy_->axis(1).to_position(*xy_->axis(1).actual_counts());
  const control::Pose6 offset =
      plant::hexa_offset_of(model_.devices.hexa_geometry, hexa_->measured_pose());
  measurement_ = RigMeasurement{};
  measurement_.table_pose_in_rig << x + offset(0), y + offset(1), offset.tail<4>();
  measurement_.arm_pose_W = setup.table_home_in_rig;  // the hand holds the grip there
  previous_pose_ = measurement_.table_pose_in_rig;
  if (emulator_) truth_.grip_wrench_W_N = emulator_->true_wrench_W();
  cycles_ = 0;
  tables_off_ = false;
  arm_off_ = false;
  fault_.clear();
}

rt::Status FrameRigBackend::start(const RigCommand& first) noexcept {
  const control::Pose6 gap = first.table_pose_in_rig - measurement_.table_pose_in_rig;
  if (gap.cwiseAbs().maxCoeff() <= kStartTolerance) return rt::Status::kOk;
  if (!emulator_) {
    fault_.set(
        "tables: the first command is %.6g m / rad from where the drives are; a rig behind "
        "frames cannot move there at once (start the scenario at the tables' home)",
        gap.cwiseAbs().maxCoeff());
    tables_off_ = true;
    return rt::Status::kFault;
  }
  // The simulator may: the emulated rig at rest at the first command, and the drives re-armed
  // there from the TPDOs it sends again (the run's first cycle then drains nothing new).
  emulator_->reposition(first.table_pose_in_rig);
  std::array<can::CanFrame, 32> frames{};
  for (std::size_t b = 0; b < host_.size(); ++b) {
    for (;;) {
      const can::IoResult got = host_[b]->receive(frames);
      for (std::size_t i = 0; i < got.count; ++i) dispatch(b, frames[i], sim_now_ns_);
      if (got.count < frames.size()) break;
    }
  }
  for (int i = 0; i < 2; ++i) xy_->axis(i).arm(sim_now_ns_);
  for (int i = 0; i < drivers::kHexaArms; ++i) hexa_->axis(i).arm(sim_now_ns_);
  if (hexa_->arm() != rt::Status::kOk) {
    fault("tables", hexa_->fault_reason().text);
    tables_off_ = true;
    return rt::Status::kFault;
  }
  const double x = xy_->axis(0).to_position(*xy_->axis(0).actual_counts());
  const double y = xy_->axis(1).to_position(*xy_->axis(1).actual_counts());
  const control::Pose6 offset =
      plant::hexa_offset_of(model_.devices.hexa_geometry, hexa_->measured_pose());
  measurement_.table_pose_in_rig << x + offset(0), y + offset(1), offset.tail<4>();
  measurement_.arm_pose_W = first.table_pose_in_rig;
  previous_pose_ = measurement_.table_pose_in_rig;
  truth_.grip_wrench_W_N = emulator_->true_wrench_W();
  return rt::Status::kOk;
}

void FrameRigBackend::fault(const char* part, const char* reason) noexcept {
  if (fault_.empty()) fault_.set("%s: %s", part, reason);
}

void FrameRigBackend::record(const char* kind, const char* part, const char* device, int node,
                             int bus, std::int64_t detectable_cycle) noexcept {
  // A missing answer that turns into silence within the same 3 cycles was the bus going quiet
  // (moth devsim killed between two frames of one cycle's answers): name that instead, from
  // the first detection on, on the bus that went quiet first (the one the fault's text names).
  const bool upgrade =
      record_.kind != nullptr && std::string_view(kind) == "can_no_answer" &&
      std::string_view(record_.kind) == "can_missing_tpdo" &&
      static_cast<std::int64_t>(cycles_) - record_.detected_cycle < kNoAnswerCycles;
  if (upgrade) {
    const std::int64_t first = record_.detected_cycle;
    const int first_bus = record_.bus;
    record_ = RigFaultRecord{};
    record_.kind = kind;
    record_.part = part;
    record_.device = device;
    record_.node = node;
    record_.bus = first_bus >= 0 ? first_bus : bus;
    record_.detected_cycle = first;
    return;
  }
  if (record_.kind != nullptr) return;
  record_.kind = kind;
  record_.part = part;
  record_.device = device;
  record_.node = node;
  record_.bus = bus;
  record_.detected_cycle = static_cast<std::int64_t>(cycles_);
  record_.detectable_cycle = detectable_cycle;
}

drivers::CspAxis& FrameRigBackend::axis(int i) noexcept {
  return i < 2 ? xy_->axis(i) : hexa_->axis(i - 2);
}

void FrameRigBackend::record_axis_fault(const char* part, int i) noexcept {
  if (record_.kind != nullptr) return;
  drivers::CspAxis& a = axis(i);
  const drivers::rig::NodeSpec* node = axis_nodes_[static_cast<std::size_t>(i)];
  const char* device = node != nullptr ? node->device.c_str() : "";
  const int bus = node != nullptr ? static_cast<int>(node->bus) : -1;
  const int id = a.node_id();
  switch (a.fault_kind()) {
    case drivers::AxisFault::kEmcy:
      record("can_emcy", part, device, id, bus);
      record_.has_emcy = true;
      record_.emcy_code = a.emcy().last().error_code;
      record_.emcy_register = a.emcy().last().error_register;
      return;
    case drivers::AxisFault::kHeartbeatLost: {
      // Detectable once the consumer time has passed since the last heartbeat.
      const double timeout_ns = a.model().heartbeat_timeout_ms * 1e6;
      const double since_start_ns =
          static_cast<double>(a.heartbeat().last_heartbeat_ns() - run_start_ns_) + timeout_ns;
      // In-process the time is the cycles'; on SocketCAN it is the monotonic clock, checked
      // every cycle, so the cycle that found it is the first one past the consumer time.
      record("can_heartbeat_lost", part, device, id, bus,
             interfaces_.empty()
                 ? static_cast<std::int64_t>(std::ceil(since_start_ns / (period_s_ * 1e9)))
                 : static_cast<std::int64_t>(cycles_));
      return;
    }
    case drivers::AxisFault::kNodeState:
      record("can_nmt_state", part, device, id, bus);
      return;
    case drivers::AxisFault::kMissingTpdo:
      record("can_missing_tpdo", part, device, id, bus,
             static_cast<std::int64_t>(cycles_) - (a.model().max_missing_tpdo_cycles - 1));
      return;
    case drivers::AxisFault::kDriveFault:
      record("drive_fault", part, device, id, bus);
      return;
    case drivers::AxisFault::kLeftOperationEnabled:
      record("drive_disabled", part, device, id, bus);
      return;
    case drivers::AxisFault::kFollowingError:
      record("following_error", part, device, id, bus);
      return;
    case drivers::AxisFault::kCommandRefused:
    case drivers::AxisFault::kNone:
      record("command_refused", part, device, id, bus);
      return;
  }
}

void FrameRigBackend::record_ft_fault() noexcept {
  if (record_.kind != nullptr) return;
  const drivers::ft::FtHealth& h = ft_.health();
  const int bus = static_cast<int>(ft_bus_);
  if (h.overload_samples > 0) {
    record("ft_overload", "F/T sensor", "ft_sensor", 0, bus);
  } else if (h.orphan_seconds + h.unpaired_firsts + h.duplicate_samples + h.malformed_samples > 0) {
    record("ft_pair_mismatch", "F/T sensor", "ft_sensor", 0, bus,
           static_cast<std::int64_t>(cycles_) - (h.consecutive_error_cycles - 1));
  } else {
    record("ft_stale", "F/T sensor", "ft_sensor", 0, bus,
           static_cast<std::int64_t>(cycles_) - (h.consecutive_error_cycles - 1));
  }
}

void FrameRigBackend::record_arm_fault() noexcept {
  if (record_.kind != nullptr) return;
  const int node = arm_node_ != nullptr ? arm_node_->node_id : 0;
  const bool missing = arm_.health().consecutive_missing > 0;
  record(missing ? "can_missing_tpdo" : "arm_fault", "slave arm", "slave_arm", node,
         static_cast<int>(arm_bus_));
}

void FrameRigBackend::mark_bus_dead(std::size_t bus) noexcept {
  bus_dead_[bus] = 1;
  if (bus == xy_bus_) xy_dead_ = true;
  if (hexa_bus_[bus]) hexa_dead_ = true;
  if (parts_.slave_arm && bus == arm_bus_) arm_off_ = true;
}

void FrameRigBackend::check_buses() noexcept {
  for (std::size_t b = 0; b < host_.size(); ++b) {
    if (bus_dead_[b] != 0) continue;
    const char* name = model_.layout.buses[b].name.c_str();
    if (host_[b]->counters().bus_state == can::BusState::kBusOff) {
      record("can_bus_off", "CAN", "", 0, static_cast<int>(b));
      rt::FaultText text;
      text.set("bus %s: the controller reports bus-off", name);
      fault("CAN", text.text);
      mark_bus_dead(b);
      continue;
    }
    if (cycles_ == 0 || bus_expected_[b] == 0) continue;
    silent_cycles_[b] = bus_answered_[b] != 0 ? 0 : silent_cycles_[b] + 1;
    if (silent_cycles_[b] >= kNoAnswerCycles) {
      record("can_no_answer", "CAN", "", 0, static_cast<int>(b),
             static_cast<std::int64_t>(cycles_) - (kNoAnswerCycles - 1));
      rt::FaultText text;
      text.set("bus %s: no answer to SYNC for %d cycles", name, silent_cycles_[b]);
      fault("CAN", text.text);
      mark_bus_dead(b);
    }
  }
}

void FrameRigBackend::classify_timeout(std::size_t first) noexcept {
  bool any = false;
  for (std::size_t i = 0; i < expected_.size(); ++i) any = any || seen_[i];
  const Expected& e = expected_[first];
  if (!any) {
    record("can_no_answer", "CAN", "", 0, static_cast<int>(e.bus));
    for (std::size_t b = 0; b < host_.size(); ++b) {
      if (bus_expected_[b] != 0 && bus_answered_[b] == 0) mark_bus_dead(b);
    }
    return;
  }
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    if (!seen_[i]) given_up_[i] = 1;
  }
  const int bus = static_cast<int>(e.bus);
  for (const drivers::rig::NodeSpec* node : axis_nodes_) {
    if (node != nullptr && node->bus == e.bus && 0x180u + node->node_id == e.id) {
      record("can_missing_tpdo", "tables", node->device.c_str(), node->node_id, bus);
      return;
    }
  }
  if (parts_.slave_arm && e.bus == ft_bus_ && e.id == ft_.second_id()) {
    record("can_missing_tpdo", "F/T sensor", "ft_sensor", 0, bus);
  } else {
    record("can_missing_tpdo", "slave arm", "slave_arm", arm_node_ ? arm_node_->node_id : 0, bus);
  }
}

void FrameRigBackend::send(std::size_t bus, std::span<const can::CanFrame> frames) noexcept {
  if (bus_dead_[bus] != 0) return;  // bus-off or nobody there: nothing to send it to
  const can::IoResult sent = host_[bus]->send(frames);
  if (sent.count != frames.size()) {
    fault("CAN", "a frame could not be queued on the bus (send queue full)");
  }
}

void FrameRigBackend::dispatch(std::size_t bus, const can::CanFrame& frame,
                               std::int64_t now_ns) noexcept {
  // In the run, the arm's state carries the SYNC counter it answers: one of an older SYNC is not
  // the answer awaited. The TPDOs and the F/T frames carry none; on one bus the frames keep their
  // order, and lock-step leaves no answer in flight when a SYNC goes out (each was awaited), so the
  // next frame of each of these ids answers the last SYNC.
  // Before the run (configure()), an answer is counted against the SYNCs sent on its bus: the
  // n-th answers the n-th SYNC.
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    if (expected_[i].bus != bus || expected_[i].id != frame.id || frame.extended) continue;
    if (!feed_devices_) {
      if (i >= drive_answers_) seen_[i] = ++bringup_answers_[i] >= sync_[bus].frames_made();
    } else {
      bus_answered_[bus] = 1;  // the bus is alive, whatever SYNC this frame answers
      if (i != arm_answer_ || (frame.len >= 1 && frame.data[0] == previous_sync_)) seen_[i] = true;
    }
  }
  if (bus == xy_bus_ && xy_->on_frame(frame, now_ns)) return;
  if (hexa_bus_[bus] && hexa_->on_frame(frame, now_ns)) return;
  if (!parts_.slave_arm || !feed_devices_) return;
  if (bus == ft_bus_ && ft_.on_frame(frame)) return;
  if (bus == arm_bus_) (void)arm_.on_frame(frame);
}

void FrameRigBackend::receive_all(std::size_t bus, std::int64_t now_ns) noexcept {
  std::array<can::CanFrame, 32> frames{};
  for (;;) {
    const can::IoResult got = host_[bus]->receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) dispatch(bus, frames[i], now_ns);
    if (got.count < frames.size()) return;
  }
}

std::size_t FrameRigBackend::await_answers(std::int64_t now_ns) noexcept {
  const std::int64_t deadline =
      monotonic_ns() + static_cast<std::int64_t>(model_.answer_timeout_s * 1e9);
  for (;;) {
    // The first answer still awaited: not seen, not given up after a timeout, on a live bus.
    std::size_t missing = expected_.size();
    for (std::size_t i = 0; i < expected_.size(); ++i) {
      if (!seen_[i] && given_up_[i] == 0 && bus_dead_[expected_[i].bus] == 0) {
        missing = i;
        break;
      }
    }
    if (missing == expected_.size() || monotonic_ns() >= deadline) return missing;
    pump_->wait_for_frames(*host_[expected_[missing].bus], deadline);
    receive_all(expected_[missing].bus, now_ns);
  }
}

bool FrameRigBackend::drain(std::int64_t now_ns) noexcept {
  std::fill(seen_.begin(), seen_.end(), false);
  std::fill(bus_answered_.begin(), bus_answered_.end(), 0);
  for (std::size_t b = 0; b < host_.size(); ++b) receive_all(b, now_ns);
  // Stepped over SocketCAN: lock-step, wait (bounded) for every answer to the last SYNC. The
  // first cycle has none to wait for (configure() awaited the bring-up's).
  if (!lock_step() || cycles_ == 0) return true;
  const std::size_t missing = await_answers(now_ns);
  if (missing == expected_.size()) return true;
  rt::FaultText text;
  text.set("no answer (id 0x%03X) to SYNC %u on bus %s within %.0f ms", expected_[missing].id,
           previous_sync_, model_.layout.buses[expected_[missing].bus].name.c_str(),
           model_.answer_timeout_s * 1e3);
  fault("CAN", text.text);
  classify_timeout(missing);
  return false;
}

void FrameRigBackend::decode(std::int64_t now_ns) noexcept {
  // A drive's fault (EMCY, heartbeat, 402 fault, missing TPDO, following error) ends the run,
  // but the tables still take the safe stop's ramp: the drives that follow decelerate within
  // their limits, a faulted one does its own fault reaction. Only a dead bus (check_buses) or
  // a refused command (write) leaves a table with its hold frames.
  drivers::XyMeasurement xy;
  if (xy_->update(now_ns, xy) != rt::Status::kOk) {
    for (int i = 0; i < 2 && record_.kind == nullptr; ++i) {
      if (axis(i).faulted()) record_axis_fault("tables", i);
    }
    fault("tables", xy_->fault_reason().text);
  }
  drivers::HexaMeasurement hexa;
  if (hexa_->update(now_ns, hexa) != rt::Status::kOk) {
    for (int i = 2; i < 2 + drivers::kHexaArms && record_.kind == nullptr; ++i) {
      if (axis(i).faulted()) record_axis_fault("tables", i);
    }
    if (record_.kind == nullptr) record("hexa_kinematics", "tables", "hexa_table", 0, -1);
    fault("tables", hexa_->fault_reason().text);
  }
  if (emulator_ && emulator_->faulted() && !tables_off_) {
    tables_off_ = true;  // the emulated servo's own limits (simulated only)
    record("emulated_servo", "tables", "", 0, -1);
    fault("tables", emulator_->fault_reason());
  }
  const control::Pose6 offset = plant::hexa_offset_of(model_.devices.hexa_geometry, hexa.pose);
  control::Pose6 pose;
  pose << xy.position.x_m + offset(0), xy.position.y_m + offset(1), offset.tail<4>();
  measurement_.table_pose_in_rig = pose;
  measurement_.table_rate_in_rig = cycles_ == 0
                                       ? control::PoseRate6::Zero()
                                       : control::PoseRate6((pose - previous_pose_) / period_s_);
  previous_pose_ = pose;
  if (!parts_.slave_arm) return;
  drivers::ft::FtReading ft;
  if (ft_.finish_cycle(now_ns, ft) != rt::Status::kOk) {
    record_ft_fault();
    fault("F/T sensor", ft_.fault_reason());
  }
  for (int i = 0; i < 6; ++i) measurement_.wrench_S_N(i) = ft.wrench_S[static_cast<std::size_t>(i)];
  drivers::slave_arm::ArmReading arm;
  if (arm_.finish_cycle(cycles_ == 0 ? std::uint8_t{0} : previous_sync_, arm) != rt::Status::kOk &&
      !arm_off_ && arm_.health().consecutive_missing == 0) {
    // The arm's own fault bit: it stopped itself and takes no command. Its state missing is
    // not that: it still takes the safe stop's ramp (below).
    arm_off_ = true;
    record_arm_fault();
    fault("slave arm", arm_.fault_reason());
  } else if (arm_.faulted()) {
    record_arm_fault();
    fault("slave arm", arm_.fault_reason());
  }
  if (arm.fresh) {
    for (int i = 0; i < 6; ++i) {
      measurement_.arm_pose_W(i) = arm.pose_W[static_cast<std::size_t>(i)];
      measurement_.arm_velocity_W_mps(i) = arm.velocity_W[static_cast<std::size_t>(i)];
    }
  }
}

rt::Status FrameRigBackend::write(const RigCommand& command) noexcept {
  const bool was_faulted = !fault_.empty();
  if (interfaces_.empty()) {
    sim_now_ns_ += static_cast<std::int64_t>(std::llround(period_s_ * 1e9));
    for (auto& bus : in_process_) bus->set_time_ns(sim_now_ns_);
    // What the answers drained now were measured from (the emulated rig's last step).
    truth_.grip_wrench_W_N = emulator_->true_wrench_W();
  }
  const std::int64_t now = now_ns();
  if (cycles_ == 0) run_start_ns_ = now;
  // 1. The answers to the previous SYNC (a stepped-mode timeout is classified in drain()).
  (void)drain(now);
  check_buses();
  decode(now);
  // 2. SYNC on every bus.
  for (std::size_t b = 0; b < host_.size(); ++b) {
    const can::CanFrame sync = sync_[b].next_frame();
    send(b, {&sync, 1});
  }
  // 3. This cycle's commands.
  std::array<can::CanFrame, 2> xy_frames;
  std::array<can::CanFrame, drivers::kHexaArms> hexa_frames;
  if (!tables_off_) {
    const drivers::XyPosition xy{command.table_pose_in_rig(0), command.table_pose_in_rig(1)};
    control::Pose6 hexa_offset;
    hexa_offset << 0.0, 0.0, command.table_pose_in_rig.tail<4>();
    const drivers::HexaPose hexa = plant::hexa_pose_of(model_.devices.hexa_geometry, hexa_offset);
    // Both tables or neither: the HEXA's IK is checked before the X-Y table records a target.
    // A table on a dead bus records nothing (its hold frames keep the last target sent).
    if (!hexa_dead_ && hexa_->command(hexa, hexa_frames) != rt::Status::kOk) {
      tables_off_ = true;
      record("command_refused", "tables", "hexa_table", 0, -1);
      fault("tables", hexa_->fault_reason().text);
    } else if (!xy_dead_ && xy_->command(xy, xy_frames) != rt::Status::kOk) {
      tables_off_ = true;
      record("command_refused", "tables", "xy_table", 0, static_cast<int>(xy_bus_));
      fault("tables", xy_->fault_reason().text);
    }
  }
  if (tables_off_ || xy_dead_) xy_frames = xy_->hold_frames();
  if (tables_off_ || hexa_dead_) hexa_frames = hexa_->hold_frames();
  send(xy_bus_, xy_frames);
  for (std::size_t i = 0; i < drivers::kHexaArms; ++i)
    send(hexa_axis_bus_[i], {&hexa_frames[i], 1});
  if (parts_.slave_arm) {
    drivers::slave_arm::Vector6 v{};
    if (!arm_off_) {
      for (int i = 0; i < 6; ++i) v[static_cast<std::size_t>(i)] = command.arm_velocity_W_mps(i);
    }
    can::CanFrame frame;
    arm_.encode_command(v, !arm_off_, false, frame);
    send(arm_bus_, {&frame, 1});
  }
  // 4. In-process: the emulated rig answers this SYNC.
  if (emulator_) {
    emulator_->service(now);
    if (emulator_->injected_fired() > injections_seen_) {
      injections_seen_ = emulator_->injected_fired();
      injected_cycle_ = static_cast<std::int64_t>(cycles_);
    }
  }
  previous_sync_ = sync_[0].last_counter();
  ++cycles_;
  return !was_faulted && !fault_.empty() ? rt::Status::kFault : rt::Status::kOk;
}

RigHealth FrameRigBackend::health() const noexcept {
  RigHealth h;
  h.tables_off = tables_off_ || (xy_dead_ && hexa_dead_);
  h.arm_off = arm_off_;
  return h;
}

}  // namespace moth::hil

namespace moth::hil {

void FrameRigBackend::report(rt::Metrics& metrics) const {
  if (record_.kind == nullptr || !metrics.set_fault_kind(record_.kind)) return;
  metrics.add_fault_field("part", record_.part);
  if (record_.device[0] != '\0') metrics.add_fault_field("device", record_.device);
  if (record_.node > 0) metrics.add_fault_field("node", record_.node);
  if (record_.bus >= 0) {
    metrics.add_fault_field("bus", model_.layout.buses[static_cast<std::size_t>(record_.bus)].name);
  }
  metrics.add_fault_field("detected_cycle", static_cast<double>(record_.detected_cycle));
  if (record_.detectable_cycle >= 0) {
    metrics.add_fault_field("detectable_cycle", static_cast<double>(record_.detectable_cycle));
  }
  if (injected_cycle_ >= 0) {
    metrics.add_fault_field("injected_cycle", static_cast<double>(injected_cycle_));
  }
  if (record_.has_emcy) {
    char hex[16];
    std::snprintf(hex, sizeof(hex), "0x%04X", record_.emcy_code);
    metrics.add_fault_field("emcy_code", hex);
    std::snprintf(hex, sizeof(hex), "0x%02X", record_.emcy_register);
    metrics.add_fault_field("emcy_register", hex);
  }
  metrics.add_fault_field("text", fault_.text);
}

}  // namespace moth::hil
