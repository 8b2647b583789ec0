#include "drivers/canopen/device_node.h"

#include <gtest/gtest.h>

#include <array>

#include "drivers/canopen/cob_id.h"
#include "drivers/canopen/nmt.h"
#include "drivers/canopen/sdo_abort.h"
#include "drivers/canopen/sdo_blocking.h"
#include "drivers/canopen/sync.h"
#include "tests/drivers/canopen/canopen_test_rig.h"

namespace moth::drivers::canopen {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class DeviceNodeTest : public ::testing::Test {
 protected:
  DeviceNodeTest() : rig_({3}), client_(3) { rig_.power_on(); }
  void send(const can::CanFrame& frame) {
    ASSERT_EQ(rig_.master().send(std::array{frame}).count, 1u);
  }
  std::uint32_t download_abort(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                               std::uint8_t size) {
    SdoLink link{rig_.master(), rig_, {}, 10 * kMs};
    try {
      sdo_download(link, client_, index, sub, value, size);
      return 0;
    } catch (const SdoError& error) {
      return error.abort_code();
    }
  }

  test::InProcessRig rig_;
  SdoClient client_;
};

TEST_F(DeviceNodeTest, BootUpMessageOnPowerOn) {
  const auto frames = test::drain_all(rig_.master());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id, 0x703u);
  EXPECT_EQ(frames[0].len, 1);
  EXPECT_EQ(frames[0].data[0], 0x00);
  EXPECT_EQ(rig_.node(0).nmt_state(), NmtState::kPreOperational);
}

TEST_F(DeviceNodeTest, MappingChecksAbortWithTheStandardCodes) {
  // RPDO1 is controlword (16) + target (32); a third 32-bit object would make 80 bits.
  EXPECT_EQ(download_abort(0x1600, 3, 0x607A0020, 4), 0u);
  EXPECT_EQ(download_abort(0x1600, 0, 3, 1), sdo_abort::kPdoLength);
  EXPECT_EQ(download_abort(0x1600, 3, 0x60990020, 4), sdo_abort::kNoObject);
  EXPECT_EQ(download_abort(0x1600, 3, 0x10000020, 4), sdo_abort::kNotMappable);
  EXPECT_EQ(download_abort(0x1600, 3, 0x607A0010, 4), sdo_abort::kParameterIncompatible);
  EXPECT_EQ(download_abort(0x1600, 3, 0x60640020, 4), sdo_abort::kNotMappable);  // read-only
  EXPECT_EQ(download_abort(0x1400, 2, 0, 1), sdo_abort::kInvalidValue);
  EXPECT_EQ(download_abort(0x6060, 0, 1, 1), sdo_abort::kInvalidValue);  // only CSP
  // Operational: the PDO parameters are in use.
  send(make_nmt_command(NmtCommand::kStart, 3));
  rig_.service_devices();
  EXPECT_EQ(rig_.node(0).nmt_state(), NmtState::kOperational);
  EXPECT_EQ(download_abort(0x1600, 0, 1, 1), sdo_abort::kDeviceState);
  EXPECT_EQ(download_abort(0x1017, 0, 50, 2), 0u);
}

TEST_F(DeviceNodeTest, RpdoLatchedAtSyncAndTpdoAnswersIt) {
  send(make_nmt_command(NmtCommand::kStart, 3));
  rig_.service_devices();
  (void)test::drain_all(rig_.master());
  SyncProducer sync;
  // Enable the drive through RPDOs (controlword, target), one SYNC per command.
  for (std::uint16_t cw : {0x0006, 0x0007, 0x000F}) {
    can::CanFrame rpdo = make_frame(0x203, 6);
    put_u16(&rpdo.data[0], cw);
    put_u32(&rpdo.data[2], 0);
    send(rpdo);
    send(sync.next_frame());
    rig_.service_devices();
  }
  EXPECT_TRUE(rig_.node(0).drive().operation_enabled());
  (void)test::drain_all(rig_.master());

  can::CanFrame rpdo = make_frame(0x203, 6);
  put_u16(&rpdo.data[0], 0x000F);
  put_u32(&rpdo.data[2], static_cast<std::uint32_t>(-5000));
  send(rpdo);
  rig_.service_devices();
  EXPECT_EQ(rig_.node(0).target_position(), 0);  // not before the SYNC
  send(sync.next_frame());
  rig_.service_devices();
  EXPECT_EQ(rig_.node(0).target_position(), -5000);
  const auto frames = test::drain_all(rig_.master());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id, 0x183u);
  ASSERT_EQ(frames[0].len, 6);
  const std::uint16_t sw = get_u16(&frames[0].data[0]);
  EXPECT_EQ(cia402::decode_statusword(sw), cia402::State::kOperationEnabled);
  EXPECT_EQ(static_cast<std::int32_t>(get_u32(&frames[0].data[2])), -5000);  // followed
  EXPECT_EQ(rig_.drive(0).last_counter, 4);
}

TEST_F(DeviceNodeTest, HeartbeatFromTheDictionaryPeriod) {
  (void)test::drain_all(rig_.master());
  EXPECT_EQ(download_abort(0x1017, 0, 20, 2), 0u);
  const std::int64_t written = rig_.now_ns();
  int beats = 0;
  for (int i = 0; i < 100; ++i) {
    rig_.advance(kMs);
    rig_.service_devices();
    for (const can::CanFrame& frame : test::drain_all(rig_.master())) {
      if (frame.id == 0x703) {
        ++beats;
        EXPECT_EQ(frame.data[0], 0x7F);  // pre-operational
      }
    }
  }
  EXPECT_EQ(rig_.now_ns() - written, 100 * kMs);
  EXPECT_EQ(beats, 5);  // every 20 ms over 100 ms
}

TEST_F(DeviceNodeTest, EmcyPutsTheDriveIntoFault) {
  (void)test::drain_all(rig_.master());
  rig_.node(0).raise_emcy({0x2310, 0x03, {}});
  const auto frames = test::drain_all(rig_.master());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id, 0x083u);
  EXPECT_EQ(rig_.node(0).drive().state(), cia402::State::kFaultReactionActive);
  EXPECT_EQ(rig_.node(0).dictionary().find(0x1001, 0)->value, 0x03u);
}

TEST_F(DeviceNodeTest, ResetCommunicationSendsANewBootUp) {
  (void)test::drain_all(rig_.master());
  send(make_nmt_command(NmtCommand::kResetCommunication, 3));
  rig_.service_devices();
  const auto frames = test::drain_all(rig_.master());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id, 0x703u);
  EXPECT_EQ(frames[0].data[0], 0x00);
}

}  // namespace
}  // namespace moth::drivers::canopen
