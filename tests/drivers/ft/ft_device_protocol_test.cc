// The sensor side of the F/T protocol: start/stop, bias, commands taking effect at SYNC, and a
// host/sensor exchange over the in-process bus.
#include "drivers/ft/ft_device_protocol.h"

#include <gtest/gtest.h>

#include <array>

#include "drivers/can/in_process_bus.h"
#include "drivers/ft/ft_driver.h"
#include "rt/core/alloc_guard.h"

namespace moth::drivers::ft {
namespace {

TEST(FtDeviceProtocol, SendsOnlyAfterStartAndUntilStop) {
  FtDeviceProtocol device;
  device.configure(rft_like_layout());
  can::CanFrame command, first, second;
  const Counts raw = {1, 2, 3, 4, 5, 6};
  EXPECT_FALSE(device.encode(raw, 0, first, second)) << "a sensor starts stopped";
  encode_command(device.layout(), FtCommand::kStart, command);
  EXPECT_TRUE(device.on_frame(command));
  EXPECT_FALSE(device.encode(raw, 0, first, second)) << "commands take effect at SYNC";
  device.latch();
  ASSERT_TRUE(device.encode(raw, 0, first, second));
  FtSample sample;
  ASSERT_EQ(decode_sample(device.layout(), first, second, sample), DecodeResult::kOk);
  EXPECT_EQ(sample.counts, raw);
  encode_command(device.layout(), FtCommand::kStop, command);
  EXPECT_TRUE(device.on_frame(command));
  device.latch();
  EXPECT_FALSE(device.encode(raw, 0, first, second));
  can::CanFrame other = command;
  other.id = 0x065;
  EXPECT_FALSE(device.on_frame(other));
  other = command;
  other.data[0] = 0x42;
  EXPECT_TRUE(device.on_frame(other));
  EXPECT_EQ(device.unknown_commands(), 1u);
}

TEST(FtDeviceProtocol, BiasReportsRelativeToTheSampleAtTheCommand) {
  FtDeviceProtocol device;
  device.configure(rft_like_layout());
  can::CanFrame command, first, second;
  encode_command(device.layout(), FtCommand::kStart, command);
  (void)device.on_frame(command);
  encode_command(device.layout(), FtCommand::kSetBias, command);
  (void)device.on_frame(command);
  device.latch();
  FtSample sample;
  const Counts at_bias = {160, -80, 1600, 50, -20, 5};
  ASSERT_TRUE(device.encode(at_bias, 0, first, second));
  ASSERT_EQ(decode_sample(device.layout(), first, second, sample), DecodeResult::kOk);
  EXPECT_EQ(sample.counts, (Counts{0, 0, 0, 0, 0, 0}));
  device.latch();
  ASSERT_TRUE(device.encode({176, -80, 1590, 50, -20, -32768}, 0, first, second));
  ASSERT_EQ(decode_sample(device.layout(), first, second, sample), DecodeResult::kOk);
  EXPECT_EQ(sample.counts, (Counts{16, 0, -10, 0, 0, -32768})) << "saturates at int16";
  encode_command(device.layout(), FtCommand::kClearBias, command);
  (void)device.on_frame(command);
  device.latch();
  ASSERT_TRUE(device.encode({176, -80, 1590, 50, -20, 5}, 0, first, second));
  ASSERT_EQ(decode_sample(device.layout(), first, second, sample), DecodeResult::kOk);
  EXPECT_EQ(sample.counts, (Counts{176, -80, 1590, 50, -20, 5}));
}

TEST(FtDeviceProtocol, EncodesAWrenchQuantisedByTheDivisors) {
  FtDeviceProtocol device;
  device.configure(rft_like_layout());
  can::CanFrame command, first, second;
  encode_command(device.layout(), FtCommand::kStart, command);
  (void)device.on_frame(command);
  device.latch();
  // 1/16 N and 1/500 Nm per count; Fz beyond int16 (2100 N = 33600 counts) saturates.
  ASSERT_TRUE(device.encode_wrench({1.03, -0.5, 2100.0, 0.0011, -0.0009, 60.0}, 0, first, second));
  FtSample sample;
  ASSERT_EQ(decode_sample(device.layout(), first, second, sample), DecodeResult::kOk);
  EXPECT_EQ(sample.counts, (Counts{16, -8, 32767, 1, 0, 30000}));
  EXPECT_EQ(sample.status, 0x04) << "the saturated Fz is reported as an overload";
}

TEST(FtDeviceProtocol, HostAndSensorOverTheBus) {
  // Host on endpoint 0, sensor on 1, at the CAN.md timing: the host's command of cycle k is
  // latched at SYNC k+1, the sample taken then is read in cycle k+2.
  can::InProcessBus bus({can::EndpointConfig{}, can::EndpointConfig{}});
  FtDriver host;
  host.configure(FtDriverConfig{});
  FtDeviceProtocol sensor;
  sensor.configure(rft_like_layout());
  std::array<can::CanFrame, 8> frames;
  FtReading reading;
  int fresh_from = -1;
  rt::AllocationCounter counter;
  for (int k = 1; k <= 12; ++k) {
    // Host: drain, finish, then commands.
    const can::IoResult got = bus.endpoint(0).receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) (void)host.on_frame(frames[i]);
    ASSERT_EQ(host.finish_cycle(k * 1'000'000, reading), rt::Status::kOk) << host.fault_reason();
    if (reading.fresh && fresh_from < 0) fresh_from = k;
    if (fresh_from > 0) {
      // The sensor sends Fx = j / 16 N for SYNC j; bias taken at SYNC 6 (command in cycle 5).
      const int sync = k - 1;
      const double expected = sync < 6 ? sync / 16.0 : (sync - 6) / 16.0;
      EXPECT_DOUBLE_EQ(reading.wrench_S[0], expected) << "cycle " << k;
    }
    can::CanFrame command;
    bool send = false;
    if (k == 1) {
      host.start_command(command);
      send = true;
    }
    if (k == 5) {
      host.bias_command(true, command);
      send = true;
    }
    if (send) {
      ASSERT_EQ(bus.endpoint(0).send({&command, 1}).count, 1u);
    }
    // Sensor: SYNC k latches what it heard before it, samples and answers; the host's command
    // of this cycle, sent after SYNC k, waits for SYNC k+1.
    sensor.latch();
    can::CanFrame out[2];
    if (sensor.encode({static_cast<std::int16_t>(k), 0, 0, 0, 0, 0}, 0, out[0], out[1])) {
      ASSERT_EQ(bus.endpoint(1).send(out).count, 2u);
    }
    const can::IoResult heard = bus.endpoint(1).receive(frames);
    for (std::size_t i = 0; i < heard.count; ++i) (void)sensor.on_frame(frames[i]);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(fresh_from, 3) << "start sent in cycle 1, latched at SYNC 2, read in cycle 3";
  EXPECT_EQ(host.health().stale_cycles, 0u);
  EXPECT_EQ(host.health().samples, 10u);
}

}  // namespace
}  // namespace moth::drivers::ft
