// The emulated F/T sensor and slave arm answering the host drivers over two in-process buses
// (F/T: classical, arm: CAN FD) at the CAN.md timing, against a plant::SlaveRig stepped
// directly with the same commands: the frames must reproduce its outputs to within one count
// (F/T) and half a resolution step (arm pose and velocity).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "control/math/pose6.h"
#include "drivers/can/in_process_bus.h"
#include "drivers/ft/ft_driver.h"
#include "drivers/slave_arm/arm_driver.h"
#include "plant/devices/ft_sensor_device.h"
#include "plant/devices/slave_arm_device.h"
#include "plant/rig/slave_rig.h"
#include "rt/core/alloc_guard.h"

namespace moth::plant {
namespace {

namespace ft = drivers::ft;
namespace sa = drivers::slave_arm;
namespace can = drivers::can;
using control::Pose6;
using control::PoseRate6;
using control::Twist6;
using control::Wrench6;

constexpr double kDt = 1e-3;
constexpr int kCycles = 600;  // past the SYNC counter's wrap at 240
constexpr std::uint32_t kSyncId = 0x080;

SlaveRigModel rig_model() {
  SlaveRigModel m;  // the arm's and the grip's defaults (config/rig/slave-rig.yaml)
  m.ft.bias << 0.10, -0.06, 0.08, 0.004, -0.003, 0.002;
  m.ft.noise_std << 0.03, 0.03, 0.03, 0.0015, 0.0015, 0.0015;
  m.ft.resolution << 1.0 / 16, 1.0 / 16, 1.0 / 16, 0.002, 0.002, 0.002;  // one layout count
  m.ft.range << 660, 660, 1980, 60, 60, 60;
  m.ft.seed = 7;
  return m;
}

std::uint8_t counter_of(int k) { return static_cast<std::uint8_t>(1 + (k - 1) % 240); }

// Where the tables hold the grip at SYNC j, and its rate.
void grip_at(int j, Pose6& pose, PoseRate6& rate) {
  const double t = j * kDt, w = 2.0 * std::numbers::pi * 0.5;
  pose << 0.2 + 0.003 * std::sin(w * t), -0.1, 0.05, 0.0, 0.0, 0.1 + 0.02 * std::sin(w * t);
  rate << 0.003 * w * std::cos(w * t), 0, 0, 0, 0, 0.02 * w * std::cos(w * t);
}

// The host's command in cycle k (as a slave law would give it).
sa::Vector6 command_at(int k) {
  const double t = k * kDt, w = 2.0 * std::numbers::pi * 0.7;
  return {0.02 * std::sin(w * t), -0.01 * std::cos(w * t), 0.005, 0.0,
          0.01 * std::sin(w * t), 0.02 * std::sin(w * t)};
}

// The command as the profile carries it: 1e-7 m/s and 1e-6 rad/s counts (arm_profile.h).
Twist6 quantised(const sa::Vector6& v) {
  Twist6 q;
  for (int i = 0; i < 6; ++i) {
    const double step = i < 3 ? 1e-7 : 1e-6;
    q(i) = std::round(v[i] / step) * step;
  }
  return q;
}

struct Reference {
  Pose6 pose;
  Twist6 velocity;
  Wrench6 reading;
};

can::CanFrame sync_frame(std::uint8_t counter) {
  can::CanFrame frame;
  frame.id = kSyncId;
  frame.len = 1;
  frame.data[0] = counter;
  return frame;
}

TEST(SlaveRigExchange, FramesReproduceTheSlaveRig) {
  const SlaveRigModel model = rig_model();
  Pose6 grip0;
  PoseRate6 rate0;
  grip_at(0, grip0, rate0);

  // The reference: SlaveRig stepped directly, the command of cycle j-1 held over period j.
  std::vector<Reference> reference(kCycles + 1);
  {
    SlaveRig rig;
    rig.configure(model, kDt);
    rig.reset(grip0);
    for (int j = 1; j <= kCycles; ++j) {
      const Twist6 command = j >= 2 ? quantised(command_at(j - 1)) : Twist6::Zero();
      Pose6 grip;
      PoseRate6 rate;
      grip_at(j, grip, rate);
      ASSERT_EQ(rig.step(command, grip, rate), rt::Status::kOk) << rig.fault_reason();
      reference[j] = {rig.arm().pose(), rig.arm().velocity(), rig.ft_reading_S()};
    }
  }

  // The emulated rig: the same SlaveRig model for the arm and the grip, the devices in front.
  can::EndpointConfig fd;
  fd.fd_frames = true;
  can::InProcessBus ft_bus({can::EndpointConfig{}, can::EndpointConfig{}}, 1);
  can::InProcessBus arm_bus({fd, fd}, 2);
  SlaveRig physics;
  physics.configure(model, kDt);
  physics.reset(grip0);
  FtSensorDevice ft_device;
  ft_device.configure(ft::rft_like_layout(), model.ft);
  ft_device.reset();
  SlaveArmDevice arm_device;
  arm_device.configure(sa::ArmProfile{});

  ft::FtDriver ft_host;
  ft_host.configure(ft::FtDriverConfig{});
  sa::ArmDriver arm_host;
  arm_host.configure(sa::ArmDriverConfig{});

  double worst_ft_counts = 0.0, worst_pose_steps = 0.0, worst_velocity_steps = 0.0;
  int ft_compared = 0, arm_compared = 0;
  std::array<can::CanFrame, 16> frames;
  rt::AllocationCounter counter;
  for (int k = 1; k <= kCycles; ++k) {
    const std::int64_t now_ns = k * 1'000'000;
    ft_bus.set_time_ns(now_ns);
    arm_bus.set_time_ns(now_ns);
    // 1. SYNC k on every bus.
    const can::CanFrame sync = sync_frame(counter_of(k));
    ASSERT_EQ(ft_bus.endpoint(0).send({&sync, 1}).count, 1u);
    ASSERT_EQ(arm_bus.endpoint(0).send({&sync, 1}).count, 1u);
    // 2. Drain the answers to SYNC k-1.
    can::IoResult got = ft_bus.endpoint(0).receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) (void)ft_host.on_frame(frames[i]);
    got = arm_bus.endpoint(0).receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) (void)arm_host.on_frame(frames[i]);
    ft::FtReading ft_reading;
    sa::ArmReading arm_reading;
    ASSERT_EQ(ft_host.finish_cycle(now_ns, ft_reading), rt::Status::kOk) << ft_host.fault_reason();
    ASSERT_EQ(arm_host.finish_cycle(k > 1 ? counter_of(k - 1) : 0, arm_reading), rt::Status::kOk)
        << arm_host.fault_reason();
    // 3. What the tasks would read, against the reference after period k-1.
    if (k >= 2) {
      ASSERT_TRUE(arm_reading.fresh) << "cycle " << k;
      const Reference& ref = reference[k - 1];
      for (int i = 0; i < 6; ++i) {
        worst_pose_steps =
            std::max(worst_pose_steps, std::abs(arm_reading.pose_W[i] - ref.pose(i)) / 1e-8);
        worst_velocity_steps =
            std::max(worst_velocity_steps,
                     std::abs(arm_reading.velocity_W[i] - ref.velocity(i)) / (i < 3 ? 1e-7 : 1e-6));
      }
      ++arm_compared;
    }
    if (k >= 3) {  // start sent in cycle 1, latched at SYNC 2, its sample read in cycle 3
      ASSERT_TRUE(ft_reading.fresh) << "cycle " << k;
      const Reference& ref = reference[k - 1];
      for (int i = 0; i < 6; ++i) {
        worst_ft_counts =
            std::max(worst_ft_counts, std::abs(ft_reading.wrench_S[i] - ref.reading(i)) *
                                          ft::counts_per_unit(ft_host.layout(), i));
      }
      ++ft_compared;
    }
    // 4. Commands.
    can::CanFrame rpdo;
    arm_host.encode_command(command_at(k), true, false, rpdo);
    ASSERT_EQ(arm_bus.endpoint(0).send({&rpdo, 1}).count, 1u);
    if (k == 1) {
      can::CanFrame start;
      ft_host.start_command(start);
      ASSERT_EQ(ft_bus.endpoint(0).send({&start, 1}).count, 1u);
    }

    // The emulated rig, in frame order on each bus: what came before SYNC is latched at it.
    got = ft_bus.endpoint(1).receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) {
      if (frames[i].id == kSyncId)
        ft_device.latch();
      else
        (void)ft_device.on_frame(frames[i]);
    }
    got = arm_bus.endpoint(1).receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) {
      if (frames[i].id == kSyncId)
        arm_device.latch(frames[i].data[0]);
      else
        (void)arm_device.on_frame(frames[i]);
    }
    // One physics period for SYNC k, then every device answers.
    Pose6 grip;
    PoseRate6 rate;
    grip_at(k, grip, rate);
    ASSERT_EQ(physics.step(arm_device.velocity_command_W(), grip, rate), rt::Status::kOk);
    ft_device.measure(wrench_in_sensor_frame(physics.true_wrench_W(), grip));
    can::CanFrame sample[2];
    if (ft_device.emit(sample[0], sample[1])) {
      ASSERT_EQ(ft_bus.endpoint(1).send(sample).count, 2u);
    }
    can::CanFrame tpdo;
    arm_device.emit(physics.arm(), tpdo);
    ASSERT_EQ(arm_bus.endpoint(1).send({&tpdo, 1}).count, 1u);
  }
  EXPECT_EQ(counter.count(), 0u) << "drivers and devices allocate nothing per cycle";
  std::printf(
      "frames vs SlaveRig over %d cycles: F/T %.3g counts, pose %.3g steps of 1e-8, "
      "velocity %.3g steps\n",
      kCycles, worst_ft_counts, worst_pose_steps, worst_velocity_steps);
  EXPECT_EQ(arm_compared, kCycles - 1);
  EXPECT_EQ(ft_compared, kCycles - 2);
  EXPECT_LE(worst_ft_counts, 1e-6) << "the same count as SlaveRig's reading";
  EXPECT_LE(worst_pose_steps, 0.5 + 1e-4);
  EXPECT_LE(worst_velocity_steps, 0.5 + 1e-4);
  EXPECT_EQ(ft_host.health().stale_cycles, 0u);
  EXPECT_EQ(ft_host.health().error_cycles, 0u);
  EXPECT_EQ(arm_host.health().missing, 0u);
  // The run exercises the sensor: forces of tens of N.
  double peak = 0.0;
  for (int j = 1; j <= kCycles; ++j) peak = std::max(peak, reference[j].reading.head<3>().norm());
  EXPECT_GT(peak, 20.0);
}

}  // namespace
}  // namespace moth::plant
