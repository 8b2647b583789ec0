// The emulated F/T sensor and slave arm: configuration checks, overload and speed trip seen by
// the host drivers over the in-process bus, and the disabled arm.
#include "plant/devices/ft_sensor_device.h"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <string>

#include "drivers/can/in_process_bus.h"
#include "drivers/ft/ft_driver.h"
#include "drivers/slave_arm/arm_driver.h"
#include "plant/devices/slave_arm_device.h"

namespace moth::plant {
namespace {

namespace ft = drivers::ft;
namespace sa = drivers::slave_arm;
namespace can = drivers::can;

FtSensorModel matching_model() {
  FtSensorModel model;
  model.resolution << 1.0 / 16, 1.0 / 16, 1.0 / 16, 0.002, 0.002, 0.002;
  model.range << 660, 660, 1980, 60, 60, 60;
  return model;
}

std::string error_of(const ft::FtLayout& layout, const FtSensorModel& model) {
  FtSensorDevice device;
  try {
    device.configure(layout, model);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FtSensorDevice, RefusesAModelThatWouldQuantiseTwice) {
  FtSensorModel model = matching_model();
  EXPECT_EQ(error_of(ft::rft_like_layout(), model), "");
  model.resolution(0) = 0.025;  // the slave rig's former 1/40 N
  EXPECT_EQ(error_of(ft::rft_like_layout(), model),
            "F/T device ft_sensor.resolution[0]: expected 0 or one count of the CAN layout "
            "(0.062500 N), got 0.025000 N (the reading would be quantised twice)");
  model = matching_model();
  model.resolution.setZero();  // the layout's rounding is then the only quantiser
  EXPECT_EQ(error_of(ft::rft_like_layout(), model), "");
}

TEST(FtSensorDevice, RefusesARangeBeyondInt16) {
  ft::FtLayout layout = ft::rft_like_layout();
  layout.counts_per_N = 40.0;  // 1/40 N: full scale 819 N
  FtSensorModel model = matching_model();
  model.resolution.head<3>().setConstant(0.025);
  EXPECT_EQ(error_of(layout, model),
            "F/T device ft_sensor.range[2]: expected at most the layout's int16 full scale "
            "819.175000 N, got 1980.000000 N");
}

TEST(FtSensorDevice, OverloadReachesTheHostAsAFaultNamingTheAxis) {
  can::InProcessBus bus({can::EndpointConfig{}, can::EndpointConfig{}});
  FtSensorDevice device;
  device.configure(ft::rft_like_layout(), matching_model());
  ft::FtDriver host;
  host.configure(ft::FtDriverConfig{});
  can::CanFrame start;
  host.start_command(start);
  ASSERT_TRUE(device.on_frame(start));
  device.latch();
  control::Wrench6 wrench;
  wrench << 10.0, 0.0, -2500.0, 0.0, 0.5, 0.0;  // Fz over its 1980 N range
  device.measure(wrench);
  EXPECT_EQ(device.overloaded_axes(), 0b000100);
  EXPECT_EQ(device.raw_counts()[2], -32767) << "full scale with the wrench's sign";
  can::CanFrame frames[2];
  ASSERT_TRUE(device.emit(frames[0], frames[1]));
  EXPECT_EQ(frames[1].data[5], 0x04) << "status byte (sample byte 13)";
  ASSERT_EQ(bus.endpoint(1).send(frames).count, 2u);
  std::array<can::CanFrame, 4> got;
  const can::IoResult n = bus.endpoint(0).receive(got);
  for (std::size_t i = 0; i < n.count; ++i) (void)host.on_frame(got[i]);
  ft::FtReading reading;
  EXPECT_EQ(host.finish_cycle(0, reading), rt::Status::kFault);
  EXPECT_STREQ(host.fault_reason(), "F/T sensor overload on Fz (status 0x04)");
}

TEST(FtSensorDevice, BiasCommandZeroesTheReadingAtTheCommand) {
  FtSensorDevice device;
  device.configure(ft::rft_like_layout(), matching_model());
  can::CanFrame command;
  ft::encode_command(device.protocol().layout(), ft::FtCommand::kStart, command);
  (void)device.on_frame(command);
  ft::encode_command(device.protocol().layout(), ft::FtCommand::kSetBias, command);
  (void)device.on_frame(command);
  device.latch();
  control::Wrench6 wrench;
  wrench << 5.0, -3.0, 40.0, 0.2, -0.1, 0.05;
  device.measure(wrench);
  can::CanFrame first, second;
  ASSERT_TRUE(device.emit(first, second));
  ft::FtSample sample;
  ASSERT_EQ(ft::decode_sample(device.protocol().layout(), first, second, sample),
            ft::DecodeResult::kOk);
  EXPECT_EQ(sample.counts, (ft::Counts{0, 0, 0, 0, 0, 0}));
  device.latch();
  wrench(2) = 41.0;  // +1 N = +16 counts on Fz
  device.measure(wrench);
  ASSERT_TRUE(device.emit(first, second));
  ASSERT_EQ(ft::decode_sample(device.protocol().layout(), first, second, sample),
            ft::DecodeResult::kOk);
  EXPECT_EQ(sample.counts, (ft::Counts{0, 0, 16, 0, 0, 0}));
}

TEST(SlaveArmDevice, SpeedTripReachesTheHostAsAFault) {
  can::EndpointConfig fd;
  fd.fd_frames = true;
  can::InProcessBus bus({fd, fd});
  sa::ArmDriver host;
  host.configure(sa::ArmDriverConfig{});
  SlaveArmDevice device;
  device.configure(sa::ArmProfile{});
  SlaveArm arm;
  arm.configure(SlaveArmModel{}, 1e-3);
  can::CanFrame rpdo;
  host.encode_command({0.3, 0, 0, 0, 0, 0}, true, false, rpdo);  // over the 0.25 m/s limit
  ASSERT_EQ(bus.endpoint(0).send({&rpdo, 1}).count, 1u);
  std::array<can::CanFrame, 4> got;
  can::IoResult n = bus.endpoint(1).receive(got);
  for (std::size_t i = 0; i < n.count; ++i) (void)device.on_frame(got[i]);
  device.latch(7);
  EXPECT_NEAR(device.velocity_command_W()(0), 0.3, 1e-12);
  EXPECT_EQ(arm.step(device.velocity_command_W()), rt::Status::kFault);
  can::CanFrame tpdo;
  device.emit(arm, tpdo);
  ASSERT_EQ(bus.endpoint(1).send({&tpdo, 1}).count, 1u);
  n = bus.endpoint(0).receive(got);
  for (std::size_t i = 0; i < n.count; ++i) (void)host.on_frame(got[i]);
  sa::ArmReading reading;
  EXPECT_EQ(host.finish_cycle(7, reading), rt::Status::kFault);
  EXPECT_STREQ(host.fault_reason(), "slave arm reports a fault (status 0x0006: speed-limit trip)");
}

TEST(SlaveArmDevice, DisabledMeansAZeroCommand) {
  SlaveArmDevice device;
  device.configure(sa::ArmProfile{});
  sa::ArmCommand command;
  command.velocity_W = {0.1, 0.0, 0.0, 0.0, 0.0, 0.2};
  command.control = 0;  // not enabled
  can::CanFrame rpdo;
  (void)sa::encode_command(device.protocol().profile(), command, rpdo);
  ASSERT_TRUE(device.on_frame(rpdo));
  device.latch(1);
  EXPECT_EQ(device.velocity_command_W(), control::Twist6::Zero());
  command.control = sa::kControlEnable;
  (void)sa::encode_command(device.protocol().profile(), command, rpdo);
  ASSERT_TRUE(device.on_frame(rpdo));
  device.latch(2);
  EXPECT_NEAR(device.velocity_command_W()(5), 0.2, 1e-12);
  SlaveArm arm;
  arm.configure(SlaveArmModel{}, 1e-3);
  can::CanFrame tpdo;
  device.emit(arm, tpdo);
  sa::ArmState state;
  ASSERT_EQ(sa::decode_state(device.protocol().profile(), tpdo, state), sa::ArmDecode::kOk);
  EXPECT_EQ(state.status, sa::kStatusEnabled);
  EXPECT_EQ(state.sync_counter, 2);
}

}  // namespace
}  // namespace moth::plant
