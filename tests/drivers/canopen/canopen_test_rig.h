#pragma once
// Test fixtures for the CANopen services and the axis drivers: an InProcessBus with the master
// on endpoint 0, DeviceNodes on the others, a FramePump that steps those devices (so the
// blocking configure-time helpers run in-process), and a test-only drive whose actual position
// follows its latched target one SYNC later. Not shipped: the rig's emulated devices live in
// plant/.
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "drivers/can/in_process_bus.h"
#include "drivers/canopen/device_node.h"
#include "drivers/canopen/frame_pump.h"

namespace moth::drivers::canopen::test {

// Follows the target at each SYNC while Operation enabled (an ideal CSP drive); optionally
// lags by `lag_counts` (a drive that cannot keep up) or stands still (stuck).
class FollowingDrive final : public DeviceApplication {
 public:
  std::int32_t lag_counts = 0;
  bool stuck = false;
  std::uint64_t syncs = 0;
  std::uint8_t last_counter = 0;

  bool on_sync(std::uint8_t counter, DeviceNode& node) override {
    ++syncs;
    last_counter = counter;
    if (node.drive().operation_enabled() && !stuck) {
      node.set_position_actual(node.target_position() - lag_counts);
    }
    return true;
  }
};

inline std::vector<can::EndpointConfig> rig_endpoints(std::size_t devices) {
  std::vector<can::EndpointConfig> endpoints(devices + 2);
  for (auto& endpoint : endpoints) endpoint.queue_capacity = 256;
  return endpoints;
}

// Endpoint 0: the master; 1..n: devices; the last: a sniffer that sees every frame.
class InProcessRig final : public FramePump {
 public:
  explicit InProcessRig(const std::vector<std::uint8_t>& node_ids,
                        std::int64_t start_ns = 1'000'000'000)
      : bus_(rig_endpoints(node_ids.size())), now_ns_(start_ns) {
    bus_.set_time_ns(now_ns_);
    for (std::size_t i = 0; i < node_ids.size(); ++i) {
      DeviceNodeConfig config;
      config.node_id = node_ids[i];
      drives_.push_back(std::make_unique<FollowingDrive>());
      nodes_.push_back(std::make_unique<DeviceNode>(config, bus_.endpoint(i + 1)));
      nodes_.back()->set_application(drives_.back().get());
      muted_.push_back(false);
    }
  }

  can::Transport& master() { return bus_.endpoint(0); }
  can::Transport& sniffer() { return bus_.endpoint(bus_.endpoint_count() - 1); }
  DeviceNode& node(std::size_t i) { return *nodes_[i]; }
  FollowingDrive& drive(std::size_t i) { return *drives_[i]; }
  // A muted device neither receives nor sends (unplugged).
  void mute(std::size_t i, bool muted) { muted_[i] = muted; }

  void power_on() {
    for (auto& node : nodes_) node->power_on(now_ns_);
  }
  void service_devices() {
    bus_.set_time_ns(now_ns_);
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      if (muted_[i]) {
        std::array<can::CanFrame, 64> sink{};
        while (bus_.endpoint(i + 1).receive(sink).count > 0) {
        }
      } else {
        nodes_[i]->service(now_ns_);
      }
    }
  }
  void advance(std::int64_t dt_ns) {
    now_ns_ += dt_ns;
    bus_.set_time_ns(now_ns_);
  }

  std::int64_t now_ns() override { return now_ns_; }
  void wait_for_frames(can::Transport&, std::int64_t deadline_ns) override {
    // The devices answer what is queued; then time moves on by one service step.
    service_devices();
    now_ns_ = std::min(deadline_ns, now_ns_ + kServiceStepNs);
    bus_.set_time_ns(now_ns_);
  }

  static constexpr std::int64_t kServiceStepNs = 100'000;  // 0.1 ms

 private:
  can::InProcessBus bus_;
  std::int64_t now_ns_;
  std::vector<std::unique_ptr<FollowingDrive>> drives_;
  std::vector<std::unique_ptr<DeviceNode>> nodes_;
  std::vector<bool> muted_;
};

// Everything waiting on a transport.
inline std::vector<can::CanFrame> drain_all(can::Transport& transport) {
  std::vector<can::CanFrame> out;
  std::array<can::CanFrame, 64> frames{};
  for (;;) {
    const can::IoResult got = transport.receive(frames);
    out.insert(out.end(), frames.begin(), frames.begin() + static_cast<long>(got.count));
    if (got.count < frames.size()) return out;
  }
}

}  // namespace moth::drivers::canopen::test
