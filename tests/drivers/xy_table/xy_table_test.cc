#include "drivers/xy_table/xy_table.h"

#include <gtest/gtest.h>

#include <string>

#include "rt/core/alloc_guard.h"
#include "tests/drivers/axis/axis_test_harness.h"
#include "tests/drivers/axis/table_rig.h"

namespace moth::drivers {
namespace {

XyTableModel model() {
  XyTableModel m{test::linear_model("x", 1), test::linear_model("y", 2)};
  m.y.counts_per_unit = -500'000.0;  // 2 um per count, mounted the other way round
  m.y.zero_offset_counts = -20000;
  return m;
}

class XyTableTest : public ::testing::Test {
 protected:
  XyTableTest() : table_(model()), rig_({&table_.axis(0), &table_.axis(1)}) { rig_.configure(); }

  rt::Status cycle(const XyPosition* target, XyMeasurement& out) {
    rig_.begin_cycle([&](const can::CanFrame& f, std::int64_t t) { table_.on_frame(f, t); });
    rt::Status status = table_.update(rig_.rig().now_ns(), out);
    std::array<can::CanFrame, 2> frames{};
    bool send = false;
    if (status == rt::Status::kOk && target != nullptr) {
      status = table_.command(*target, frames);
      send = status == rt::Status::kOk;
    }
    rig_.end_cycle(send ? &frames : nullptr);
    return status;
  }

  XyTable table_;
  test::TableRig rig_;
};

TEST_F(XyTableTest, MovesInMetresThroughBothScalings) {
  XyMeasurement out;
  XyPosition target;
  for (int k = 0; k < 100; ++k) {
    target = {0.0002 * k, -0.0003 * k};  // 0.2 and 0.3 m/s
    ASSERT_EQ(cycle(&target, out), rt::Status::kOk) << table_.fault_reason().text;
  }
  // Two cycles later the actual is the target of k = 97 (y quantised to 2 um).
  for (int k = 0; k < 2; ++k) ASSERT_EQ(cycle(&target, out), rt::Status::kOk);
  EXPECT_TRUE(out.fresh);
  EXPECT_NEAR(out.position.x_m, 0.0002 * 99, 0.5e-6);
  EXPECT_NEAR(out.position.y_m, -0.0003 * 99, 1.0e-6);
  // The y drive holds counts = -500000 * y - 20000.
  EXPECT_EQ(rig_.rig().node(1).target_position(), -500'000 * -0.0297 - 20000);
}

TEST_F(XyTableTest, ACommandOneAxisRefusesMovesNeither) {
  XyMeasurement out;
  const XyPosition ok{0.0001, 0.0001};
  ASSERT_EQ(cycle(&ok, out), rt::Status::kOk);
  const std::uint64_t sent = rig_.rig().master().counters().frames_sent;
  std::array<can::CanFrame, 2> frames{};
  EXPECT_EQ(table_.command({0.0002, 0.0101}, frames), rt::Status::kFault);  // y: 10 mm step
  EXPECT_EQ(frames[0].len, 0);                                              // nothing filled
  EXPECT_DOUBLE_EQ(table_.axis(0).last_target(), 0.0001);  // x did not record the target
  EXPECT_EQ(rig_.rig().master().counters().frames_sent, sent);
  EXPECT_STREQ(table_.fault_reason().text,
               "xy table: axis y: step 0.01 m in one cycle (target 0.0101 m from 0.0001 m) exceeds "
               "the speed limit of 0.0005 m per cycle; not sent");
}

TEST_F(XyTableTest, NothingAllocatesPerCycle) {
  XyMeasurement out;
  XyPosition target{0.0, 0.0};
  ASSERT_EQ(cycle(&target, out), rt::Status::kOk);
  rig_.begin_cycle([&](const can::CanFrame& f, std::int64_t t) { table_.on_frame(f, t); });
  std::array<can::CanFrame, 2> frames{};
  rt::AllocationCounter counter;
  const rt::Status update = table_.update(rig_.rig().now_ns(), out);
  const rt::Status command = table_.command({0.0001, -0.0001}, frames);
  (void)table_.hold_frames();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(update, rt::Status::kOk);
  EXPECT_EQ(command, rt::Status::kOk);
}

TEST(XyTableModelCheck, RefusesRotaryAxesAndSharedNodes) {
  XyTableModel m = model();
  m.y.node_id = 1;
  EXPECT_THROW(XyTable{m}, std::invalid_argument);
  m = model();
  m.x.unit = "rad";
  try {
    XyTable table(m);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "xy table: axis x: unit: expected \"m\", got \"rad\"");
  }
}

}  // namespace
}  // namespace moth::drivers
