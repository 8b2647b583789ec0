// The host-side F/T driver on an in-process bus: pairing errors counted exactly, staleness,
// the fault after N error cycles, overload naming the axis, and no allocation per cycle.
#include "drivers/ft/ft_driver.h"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "drivers/can/in_process_bus.h"
#include "drivers/ft/ft_codec.h"
#include "rt/core/alloc_guard.h"

namespace moth::drivers::ft {
namespace {

// A host endpoint (0) and a sensor endpoint (1) on one bus; the test plays the sensor.
class FtDriverBus : public ::testing::Test {
 protected:
  FtDriverBus() : bus_({can::EndpointConfig{}, can::EndpointConfig{}}) {}

  void SetUp() override {
    FtDriverConfig config;
    config.max_consecutive_error_cycles = 7;
    driver_.configure(config);
    can::CanFrame start;
    driver_.start_command(start);
    ASSERT_EQ(host().send({&start, 1}).count, 1u);
  }

  can::Transport& host() { return bus_.endpoint(0); }
  can::Transport& sensor() { return bus_.endpoint(1); }

  // A sample with Fx = fx_counts, as the sensor would send it.
  void sample_frames(std::int16_t fx_counts, can::CanFrame& first, can::CanFrame& second,
                     std::uint8_t status = 0) {
    FtSample sample;
    sample.counts = {fx_counts, 0, 0, 0, 0, 0};
    sample.status = status;
    encode_sample(driver_.layout(), sample, first, second);
  }
  void send(const std::vector<char>& which, std::int16_t fx_counts = 16) {
    can::CanFrame first, second;
    sample_frames(fx_counts, first, second);
    for (char c : which) {
      const can::CanFrame& frame = c == '1' ? first : second;
      ASSERT_EQ(sensor().send({&frame, 1}).count, 1u);
    }
  }
  // One executive cycle: drain, then finish.
  rt::Status cycle(FtReading& reading) {
    std::array<can::CanFrame, 16> frames;
    const can::IoResult got = host().receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) (void)driver_.on_frame(frames[i]);
    now_ns_ += 1'000'000;
    return driver_.finish_cycle(now_ns_, reading);
  }

  can::InProcessBus bus_;
  FtDriver driver_;
  std::int64_t now_ns_ = 0;
};

TEST_F(FtDriverBus, PairingErrorsAreCountedExactly) {
  FtReading r;
  // The sensor hears the start command; the cycle after it may end without a sample.
  std::array<can::CanFrame, 4> heard;
  ASSERT_EQ(sensor().receive(heard).count, 1u);
  EXPECT_EQ(decode_command(driver_.layout(), heard[0]), FtCommand::kStart);
  EXPECT_EQ(cycle(r), rt::Status::kOk);  // start latency: no error
  EXPECT_FALSE(r.fresh);
  EXPECT_EQ(driver_.health().stale_cycles, 0u);

  send({'1', '2'}, 32);  // a good sample: Fx = 2 N
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_TRUE(r.fresh);
  EXPECT_DOUBLE_EQ(r.wrench_S[0], 2.0);
  EXPECT_EQ(driver_.health().error_cycles, 0u);

  send({'2'});  // second without its first: orphan, and no sample: stale
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_FALSE(r.fresh);
  EXPECT_DOUBLE_EQ(r.wrench_S[0], 2.0) << "the last good sample is held";
  send({'1', '1', '2'}, 48);  // two firsts: one unpaired first, then a sample
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_TRUE(r.fresh);
  EXPECT_DOUBLE_EQ(r.wrench_S[0], 3.0);
  send({'1'});  // a pair split across cycles: unpaired first and stale here...
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  send({'2', '1', '2'});  // ...its second an orphan here, then a good sample
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_TRUE(r.fresh);
  send({'1', '2', '1', '2'});  // two samples in one cycle: a duplicate
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_EQ(cycle(r), rt::Status::kOk);  // nothing: stale (the 6th error cycle in a row)

  const FtHealth& h = driver_.health();
  EXPECT_EQ(h.orphan_seconds, 2u);
  EXPECT_EQ(h.unpaired_firsts, 2u);
  EXPECT_EQ(h.duplicate_samples, 1u);
  EXPECT_EQ(h.stale_cycles, 3u);
  EXPECT_EQ(h.malformed_samples, 0u);
  EXPECT_EQ(h.samples, 5u);
  EXPECT_EQ(h.cycles, 8u);
  EXPECT_EQ(h.error_cycles, 6u);
  EXPECT_EQ(h.consecutive_error_cycles, 6);
  EXPECT_FALSE(driver_.faulted());

  EXPECT_EQ(cycle(r), rt::Status::kFault);  // the 7th: N = 7 consecutive error cycles
  EXPECT_STREQ(driver_.fault_reason(),
               "F/T sensor: 7 consecutive cycles with frame errors (last: no sample for this "
               "cycle (stale))");
  send({'1', '2'});
  EXPECT_EQ(cycle(r), rt::Status::kFault) << "the fault latches";
}

TEST_F(FtDriverBus, AGoodCycleEndsTheRun) {
  FtReading r;
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(cycle(r), rt::Status::kOk);  // 6 stale cycles
  send({'1', '2'});
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_EQ(driver_.health().consecutive_error_cycles, 0);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_EQ(driver_.health().stale_cycles, 12u);
  EXPECT_FALSE(driver_.faulted());
}

TEST_F(FtDriverBus, MalformedSampleIsCounted) {
  FtReading r;
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  can::CanFrame first, second;
  sample_frames(16, first, second);
  first.data[0] = 0x0A;  // not the FT-data tag
  ASSERT_EQ(sensor().send({&first, 1}).count, 1u);
  ASSERT_EQ(sensor().send({&second, 1}).count, 1u);
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_EQ(driver_.health().malformed_samples, 1u);
  EXPECT_EQ(driver_.health().samples, 0u);
  EXPECT_EQ(driver_.health().stale_cycles, 1u);
}

TEST_F(FtDriverBus, OverloadIsAFaultNamingTheAxes) {
  FtReading r;
  EXPECT_EQ(cycle(r), rt::Status::kOk);
  can::CanFrame first, second;
  sample_frames(16, first, second, status_of_overload(driver_.layout(), 0b010100));  // Fz, Ty
  ASSERT_EQ(sensor().send({&first, 1}).count, 1u);
  ASSERT_EQ(sensor().send({&second, 1}).count, 1u);
  EXPECT_EQ(cycle(r), rt::Status::kFault);
  EXPECT_STREQ(driver_.fault_reason(), "F/T sensor overload on Fz, Ty (status 0x14)");
  EXPECT_EQ(driver_.health().overload_samples, 1u);
}

TEST_F(FtDriverBus, NoStaleCyclesOnceStopped) {
  FtReading r;
  can::CanFrame stop;
  driver_.stop_command(stop);
  EXPECT_EQ(stop.data[0], 0x0C);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(cycle(r), rt::Status::kOk);
  EXPECT_EQ(driver_.health().stale_cycles, 0u);
}

TEST_F(FtDriverBus, PerCycleCallsDoNotAllocate) {
  FtReading r;
  can::CanFrame first, second, command;
  std::array<can::CanFrame, 16> frames;
  rt::AllocationCounter counter;
  for (int k = 0; k < 200; ++k) {
    sample_frames(static_cast<std::int16_t>(k), first, second, k == 198 ? 0x01 : 0);
    if (k % 7 != 3) (void)sensor().send({&first, 1});  // some orphans and stale cycles too
    (void)sensor().send({&second, 1});
    const can::IoResult got = host().receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) (void)driver_.on_frame(frames[i]);
    (void)driver_.finish_cycle(k * 1'000'000, r);
    driver_.bias_command(true, command);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(driver_.faulted()) << "the overload of cycle 198 (the fault path is included)";
}

TEST(FtDriverConfig, RefusesBadValues) {
  FtDriverConfig config;
  config.max_consecutive_error_cycles = 0;
  FtDriver driver;
  try {
    driver.configure(config);
    FAIL() << "accepted N = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "F/T driver max_consecutive_error_cycles: expected >= 1, got 0");
  }
}

}  // namespace
}  // namespace moth::drivers::ft
