// The CSP axis configured and run over a real vcan (tools/vcan-run): the master on one
// SocketCanTransport, a test drive (DeviceNode) on another, SocketCanFramePump blocking in
// poll() for the configure-time answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "drivers/axis/axis_configure.h"
#include "drivers/axis/csp_axis.h"
#include "drivers/can/socketcan_transport.h"
#include "drivers/canopen/device_node.h"
#include "drivers/canopen/frame_pump.h"
#include "tests/drivers/axis/axis_test_harness.h"

namespace moth::drivers {
namespace {

// The drive is on the same thread: before each poll() it reads and answers what reached its
// socket, so the master's poll() wakes on a real socket with the answers.
class ServicedPump final : public canopen::FramePump {
 public:
  explicit ServicedPump(canopen::DeviceNode& node) : node_(node) {}
  std::int64_t now_ns() override { return real_.now_ns(); }
  void wait_for_frames(can::Transport& transport, std::int64_t deadline_ns) override {
    node_.service(real_.now_ns());
    real_.wait_for_frames(transport, std::min(deadline_ns, real_.now_ns() + 200'000));
  }

 private:
  canopen::SocketCanFramePump real_;
  canopen::DeviceNode& node_;
};

can::SocketCanOptions on(const char* interface) {
  can::SocketCanOptions options;
  options.interface = interface;
  return options;
}

TEST(CspAxisVcan, ConfigureBySdoBringUpAndRunOverSocketCan) {
  can::SocketCanTransport master(on("vcan0"));
  can::SocketCanTransport device_socket(on("vcan0"));
  canopen::DeviceNodeConfig config;
  config.node_id = 5;
  canopen::DeviceNode node(config, device_socket);
  canopen::test::FollowingDrive drive;
  node.set_application(&drive);
  ServicedPump pump(node);
  node.power_on(pump.now_ns());
  const CspAxisModel model = test::linear_model("x", 5);
  node.set_position_actual(model.zero_offset_counts);  // the drive stands at 0 m

  CspAxis axis(model);
  canopen::SyncProducer sync;
  std::array<AxisBus, 1> buses{AxisBus{&master, &sync, {&axis}, {}}};
  try {
    configure_axes(buses, pump);
  } catch (const std::exception& error) {
    const canopen::PdoMapping& rx = node.rpdo_mapping(0);
    FAIL() << error.what() << "; device: NMT " << canopen::to_string(node.nmt_state())
           << ", controlword 0x" << std::hex << node.controlword() << ", RPDO1 id 0x" << rx.cob_id
           << " entries " << std::dec << int(rx.entry_count) << ", length errors "
           << node.rpdo_length_errors() << ", syncs " << drive.syncs << ", skipped "
           << node.skipped_syncs() << ", send failures " << node.send_failures();
  }
  EXPECT_EQ(node.dictionary().find(0x6060, 0)->value, 8u);
  EXPECT_EQ(node.dictionary().find(0x1A00, 2)->value, 0x60640020u);
  EXPECT_EQ(node.drive().state(), canopen::cia402::State::kOperationEnabled);

  // Run cycles in the executive's order; the drive answers right after the RPDO (vcan delivers
  // within send()).
  std::array<can::CanFrame, 16> frames{};
  AxisFeedback feedback;
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(master.send(std::array{sync.next_frame()}).count, 1u);
    const std::int64_t now = pump.now_ns();
    for (;;) {
      const can::IoResult got = master.receive(frames);
      for (std::size_t i = 0; i < got.count; ++i) axis.on_frame(frames[i], now);
      if (got.count < frames.size()) break;
    }
    ASSERT_EQ(axis.update(now, feedback), rt::Status::kOk) << axis.fault_reason().text;
    if (k >= 2) {
      EXPECT_NEAR(feedback.position, 0.0001 * (k - 2), 0.5e-6) << k;
    }
    can::CanFrame rpdo;
    ASSERT_EQ(axis.command(0.0001 * k, rpdo), rt::Status::kOk) << axis.fault_reason().text;
    ASSERT_EQ(master.send(std::array{rpdo}).count, 1u);
    node.service(pump.now_ns());
  }
}

}  // namespace
}  // namespace moth::drivers
