#include "drivers/hexa_table/hexa_table.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "rt/core/alloc_guard.h"
#include "tests/drivers/axis/table_rig.h"

namespace moth::drivers {
namespace {

constexpr double kPi = 3.14159265358979323846;

CspAxisModel crank_axis() {
  CspAxisModel axis;
  axis.unit = "rad";
  axis.counts_per_unit = 1048576.0 / (2.0 * kPi);  // 20-bit encoder per turn
  axis.max_step_per_cycle = 0.005;                 // 5 rad/s at 1 kHz
  axis.max_following_error = 0.002;
  return axis;
}

std::vector<CspAxis*> axes_of(HexaTable& table) {
  std::vector<CspAxis*> axes;
  for (int i = 0; i < kHexaArms; ++i) axes.push_back(&table.axis(i));
  return axes;
}

HexaPose displaced(const HexaPose& home, const Eigen::Vector3d& dp_m,
                   const Eigen::Vector3d& dphi_rad) {
  HexaPose pose = home;
  pose.p_BP_m += dp_m;
  const double angle = dphi_rad.norm();
  if (angle > 0.0) pose.R_BP = Eigen::AngleAxisd(angle, dphi_rad / angle) * home.R_BP;
  return pose;
}

double rotation_error_rad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d e = a * b.transpose();
  return 0.5 * Eigen::Vector3d(e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1)).norm();
}

class HexaTableTest : public ::testing::Test {
 protected:
  HexaTableTest()
      : table_(make_hexa_table_model(make_symmetric_hexa_geometry(), crank_axis(), 11)),
        rig_(axes_of(table_)) {
    rig_.configure();
    EXPECT_EQ(table_.arm(), rt::Status::kOk);
  }

  rt::Status cycle(const HexaPose* target, HexaMeasurement& out) {
    rig_.begin_cycle([&](const can::CanFrame& f, std::int64_t t) { table_.on_frame(f, t); });
    rt::Status status = table_.update(rig_.rig().now_ns(), out);
    std::array<can::CanFrame, kHexaArms> frames{};
    bool send = false;
    if (status == rt::Status::kOk && target != nullptr) {
      status = table_.command(*target, frames);
      send = status == rt::Status::kOk;
    }
    rig_.end_cycle(send ? &frames : nullptr);
    return status;
  }

  HexaTable table_;
  test::TableRig rig_;
};

TEST_F(HexaTableTest, PoseCommandComesBackAsTheMeasuredPose) {
  const HexaPose& home = table_.model().geometry.home;
  HexaMeasurement out;
  HexaPose target = home;
  // 200 ms towards a pose 20 mm / 4 deg away (0.1 m/s, 0.35 rad/s: within the crank speed).
  const Eigen::Vector3d dp(0.02, -0.01, 0.015);
  const Eigen::Vector3d dphi = Eigen::Vector3d(0.03, -0.05, 0.04);
  for (int k = 1; k <= 200; ++k) {
    target = displaced(home, dp * (k / 200.0), dphi * (k / 200.0));
    ASSERT_EQ(cycle(&target, out), rt::Status::kOk) << table_.fault_reason().text;
  }
  for (int k = 0; k < 2; ++k) ASSERT_EQ(cycle(&target, out), rt::Status::kOk);
  ASSERT_TRUE(out.fresh);
  // The measured pose is FK of the quantised crank angles: exactly (1e-9) what FK gives for
  // the angles the drives hold, ...
  CrankAngles held;
  for (int i = 0; i < kHexaArms; ++i) {
    held[i] = rig_.rig().node(static_cast<std::size_t>(i)).target_position() /
              crank_axis().counts_per_unit;
  }
  HexaPose expected = home;
  ASSERT_TRUE(forward_kinematics(table_.model().geometry, held, expected).status.ok());
  EXPECT_LT((out.pose.p_BP_m - expected.p_BP_m).norm(), 1e-9);
  EXPECT_LT(rotation_error_rad(out.pose.R_BP, expected.R_BP), 1e-9);
  // ... and within the encoder's quantisation of the commanded pose: half a count is 3e-6 rad
  // of crank, a few um at the platform.
  EXPECT_LT((out.pose.p_BP_m - target.p_BP_m).norm(), 1e-5);
  EXPECT_LT(rotation_error_rad(out.pose.R_BP, target.R_BP), 1e-4);
  EXPECT_LE(out.fk_iterations, 3);  // warm-started
}

TEST_F(HexaTableTest, UnreachablePoseIsRefusedWithThePoseAndTheArm) {
  HexaMeasurement out;
  ASSERT_EQ(cycle(nullptr, out), rt::Status::kOk);
  const std::uint64_t sent = rig_.rig().master().counters().frames_sent;
  HexaPose far = table_.model().geometry.home;
  far.p_BP_m.z() += 0.5;
  std::array<can::CanFrame, kHexaArms> frames{};
  EXPECT_EQ(table_.command(far, frames), rt::Status::kFault);
  EXPECT_EQ(rig_.rig().master().counters().frames_sent, sent);
  const std::string reason = table_.fault_reason().text;
  EXPECT_EQ(reason.rfind("hexa table: pose p (0, 0, 0.822", 0), 0u) << reason;
  EXPECT_NE(reason.find("rotation vector (0, 0, 0) rad refused: hexa arm 0: unreachable"),
            std::string::npos)
      << reason;
  EXPECT_NE(reason.find("; not sent"), std::string::npos);
}

TEST_F(HexaTableTest, ACrankStepBeyondTheSpeedLimitMovesNoArm) {
  HexaMeasurement out;
  ASSERT_EQ(cycle(nullptr, out), rt::Status::kOk);
  // 5 mm up in one cycle: every crank would turn by more than 0.005 rad.
  const HexaPose jump = displaced(table_.model().geometry.home, {0, 0, 0.005}, {0, 0, 0});
  std::array<can::CanFrame, kHexaArms> frames{};
  EXPECT_EQ(table_.command(jump, frames), rt::Status::kFault);
  for (int i = 0; i < kHexaArms; ++i) EXPECT_DOUBLE_EQ(table_.axis(i).last_target(), 0.0) << i;
  EXPECT_EQ(std::string(table_.fault_reason().text).rfind("hexa table: axis hexa1: step ", 0), 0u)
      << table_.fault_reason().text;
}

TEST_F(HexaTableTest, DriveFaultOnOneArmFaultsTheTable) {
  HexaMeasurement out;
  ASSERT_EQ(cycle(nullptr, out), rt::Status::kOk);
  rig_.rig().node(3).raise_emcy({0x4210, 0x09, {}});
  EXPECT_EQ(cycle(nullptr, out), rt::Status::kFault);
  EXPECT_STREQ(table_.fault_reason().text,
               "hexa table: axis hexa4: EMCY from node 14: 0x4210 (device temperature), register "
               "0x09 (generic, temperature)");
}

TEST_F(HexaTableTest, NothingAllocatesPerCycle) {
  HexaMeasurement out;
  ASSERT_EQ(cycle(nullptr, out), rt::Status::kOk);
  rig_.begin_cycle([&](const can::CanFrame& f, std::int64_t t) { table_.on_frame(f, t); });
  const HexaPose pose = displaced(table_.model().geometry.home, {1e-4, 0, 0}, {0, 0, 1e-4});
  HexaPose far = table_.model().geometry.home;
  far.p_BP_m.z() += 0.5;
  std::array<can::CanFrame, kHexaArms> frames{};
  rt::AllocationCounter counter;
  const rt::Status update = table_.update(rig_.rig().now_ns(), out);
  const rt::Status command = table_.command(pose, frames);
  const rt::Status refused = table_.command(far, frames);
  (void)table_.disable_frames();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(update, rt::Status::kOk);
  EXPECT_EQ(command, rt::Status::kOk);
  EXPECT_EQ(refused, rt::Status::kFault);
}

TEST(HexaTableModelCheck, AxisLimitsBeyondTheCrankTravelAreRefused) {
  HexaTableModel model = make_hexa_table_model(make_symmetric_hexa_geometry(), crank_axis(), 11);
  model.arms[2].position_max = 1.5;
  try {
    HexaTable table(model);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "hexa table: arms[2] (axis hexa3): position limits [-1.200000, 1.500000] rad: "
                 "expected within the crank travel [-1.200000, 1.200000] rad");
  }
  model = make_hexa_table_model(make_symmetric_hexa_geometry(), crank_axis(), 11);
  model.arms[5].node_id = 11;
  EXPECT_THROW(HexaTable{model}, std::invalid_argument);
}

}  // namespace
}  // namespace moth::drivers
