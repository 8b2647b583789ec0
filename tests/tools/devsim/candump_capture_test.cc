// The capture checker of the two-process vcan test (candump_capture.h) on captures made here from
// the shipped rig's layout: a clean one passes, and each kind of missing, extra, late or
// malformed frame is named. So the vcan test's verdict can fail.
#include "tests/tools/devsim/candump_capture.h"

#include <gtest/gtest.h>

#include <string>

#include "drivers/canopen/sync.h"
#include "hil/config/reader.h"
#include "hil/config/rig_layout_reader.h"

namespace moth::test::candump {
namespace {

drivers::rig::RigLayout shipped_rig() {
  auto doc =
      hil::config::Document::load(std::string(MOTH_SOURCE_DIR) + "/config/rig/space-rig.yaml");
  hil::config::Map root = doc.root();
  drivers::rig::RigLayout rig = hil::config::read_rig_layout(root);
  root.done();
  doc.throw_if_errors();
  return rig;
}

Frame frame(std::uint32_t id, std::size_t len, bool fd = false, std::uint8_t byte0 = 0) {
  Frame f;
  f.id = id;
  f.len = static_cast<std::uint8_t>(len);
  f.fd = fd;
  f.bit_rate_switch = fd;
  f.data[0] = byte0;
  return f;
}

// What the shipped rig's buses carry in a stepped two-process run: configure traffic, `bringup`
// lock-step bring-up cycles (no arm command), then `run` cycles with everything.
struct Capture {
  std::vector<std::vector<Frame>> buses;
  std::uint8_t counter = 0;
};

void add_cycle(const drivers::rig::RigLayout& rig, Capture& capture, bool run) {
  capture.counter = drivers::canopen::next_sync_counter(capture.counter);
  for (std::size_t b = 0; b < rig.buses.size(); ++b) {
    capture.buses[b].push_back(frame(0x080, 1, false, capture.counter));
    for (const auto& node : rig.nodes) {
      if (node.bus != b) continue;
      switch (node.kind) {
        case drivers::rig::NodeKind::kCia402Axis:
          capture.buses[b].push_back(frame(0x200u + node.node_id, 6));
          capture.buses[b].push_back(frame(0x180u + node.node_id, 6));
          break;
        case drivers::rig::NodeKind::kFtSensor:
          capture.buses[b].push_back(frame(node.sample_ids[0], 8));
          capture.buses[b].push_back(frame(node.sample_ids[1], 8));
          break;
        case drivers::rig::NodeKind::kSlaveArm:
          if (run) capture.buses[b].push_back(frame(0x200u + node.node_id, 20, true));
          capture.buses[b].push_back(frame(0x180u + node.node_id, 48, true, capture.counter));
          break;
      }
    }
  }
}

Capture make_capture(const drivers::rig::RigLayout& rig, int bringup, int run) {
  Capture capture;
  capture.buses.resize(rig.buses.size());
  for (const auto& node : rig.nodes) {
    auto& bus = capture.buses[node.bus];
    if (node.kind == drivers::rig::NodeKind::kCia402Axis) {
      bus.push_back(frame(0x700u + node.node_id, 1));  // boot-up
      bus.push_back(frame(0x000, 2));
      bus.push_back(frame(0x600u + node.node_id, 8));
      bus.push_back(frame(0x580u + node.node_id, 8));
    } else if (node.kind == drivers::rig::NodeKind::kFtSensor) {
      bus.push_back(frame(node.command_id, 8));
    }
  }
  for (int i = 0; i < bringup; ++i) add_cycle(rig, capture, false);
  for (int i = 0; i < run; ++i) add_cycle(rig, capture, true);
  return capture;
}

bool names(const Report& report, const std::string& text) {
  for (const std::string& e : report.errors) {
    if (e.find(text) != std::string::npos) return true;
  }
  return false;
}

std::size_t index_of(const std::vector<Frame>& frames, std::uint32_t id, std::size_t nth) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].id == id && nth-- == 0) return i;
  }
  return frames.size();
}

TEST(CandumpCapture, ParsesClassicalFdRemoteAndErrorLines) {
  std::string interface, error;
  Frame f;
  ASSERT_TRUE(parse_line("(1702740000.123456) vcan0 080#0B", interface, f, error)) << error;
  EXPECT_EQ(interface, "vcan0");
  EXPECT_EQ(f.id, 0x080u);
  EXPECT_EQ(f.len, 1);
  EXPECT_EQ(f.data[0], 0x0B);
  EXPECT_FALSE(f.fd);
  ASSERT_TRUE(parse_line("(1.000000) vcan4 18A##1" + std::string(96, 'A'), interface, f, error));
  EXPECT_TRUE(f.fd);
  EXPECT_TRUE(f.bit_rate_switch);
  EXPECT_EQ(f.len, 48);
  EXPECT_EQ(f.data[47], 0xAA);
  ASSERT_TRUE(parse_line("(1.000000) vcan1 123#R", interface, f, error));
  EXPECT_TRUE(f.remote);
  ASSERT_TRUE(parse_line("(1.000000) vcan1 20000040#0000000000000000", interface, f, error));
  EXPECT_TRUE(f.error);
  EXPECT_EQ(f.id, 0x40u);
  ASSERT_TRUE(parse_line("(1.000000) vcan1 12345678#", interface, f, error));
  EXPECT_TRUE(f.extended);
  EXPECT_EQ(f.len, 0);
}

TEST(CandumpCapture, RefusesMalformedLinesAndDrops) {
  std::string interface, error;
  Frame f;
  EXPECT_FALSE(parse_line("vcan0 080#0B", interface, f, error));
  EXPECT_FALSE(parse_line("(1.0) vcan0 0800#0B", interface, f, error));
  EXPECT_FALSE(parse_line("(1.0) vcan0 080#0B1", interface, f, error));
  EXPECT_FALSE(parse_line("(1.0) vcan0 080#001122334455667788", interface, f, error));
  EXPECT_FALSE(parse_line("(1.0) vcan0 080##1" + std::string(26, '0'), interface, f, error));
  EXPECT_FALSE(parse_line("DROPCOUNT: dropped 3 CAN frames on 'vcan0' socket (total drops 3)",
                          interface, f, error));
  EXPECT_NE(error.find("lost frames"), std::string::npos);
}

TEST(CandumpCapture, ACleanCaptureOfTheShippedRigMatches) {
  const auto rig = shipped_rig();
  const Capture capture = make_capture(rig, 10, 300);  // 300 run cycles: the counter wraps
  const Report report = check(rig, capture.buses, 300);
  EXPECT_EQ(report.error_count, 0u) << (report.errors.empty() ? "" : report.errors.front());
  ASSERT_EQ(report.buses.size(), 5u);
  EXPECT_EQ(report.buses[0].cycles, 310u);
  EXPECT_EQ(report.buses[0].bringup_cycles, 10u);
  EXPECT_EQ(report.buses[0].configure_frames.at("SDO request"), 2u);
  EXPECT_EQ(report.buses[4].configure_frames.at("F/T command"), 1u);
}

TEST(CandumpCapture, HeartbeatsAreCountedOnlyInStateOperational) {
  const auto rig = shipped_rig();
  Capture capture = make_capture(rig, 3, 20);
  auto& xy = capture.buses[0];
  xy.insert(xy.begin() + static_cast<std::ptrdiff_t>(index_of(xy, 0x080, 5)) + 1,
            frame(0x701, 1, false, 0x05));
  Report report = check(rig, capture.buses, 20);
  EXPECT_EQ(report.error_count, 0u);
  EXPECT_EQ(report.buses[0].heartbeats.at(0x701), 1u);
  xy.insert(xy.begin() + static_cast<std::ptrdiff_t>(index_of(xy, 0x080, 9)) + 1,
            frame(0x702, 1, false, 0x7F));
  report = check(rig, capture.buses, 20);
  EXPECT_TRUE(names(report, "heartbeat 0x702 not in state operational")) << report.errors[0];
}

TEST(CandumpCapture, AMissingTpdoIsNamedWithItsCycle) {
  const auto rig = shipped_rig();
  Capture capture = make_capture(rig, 3, 20);
  auto& hexa_b = capture.buses[2];
  hexa_b.erase(hexa_b.begin() + static_cast<std::ptrdiff_t>(index_of(hexa_b, 0x184, 7)));
  const Report report = check(rig, capture.buses, 20);
  EXPECT_EQ(report.error_count, 1u);
  EXPECT_TRUE(names(report, "bus hexa-b, cycle 8 (SYNC 8, run)")) << report.errors[0];
  EXPECT_TRUE(names(report, "0x184 0 times, expected 1"));
}

TEST(CandumpCapture, ADuplicateAnExtraAndAnUnknownFrameAreNamed) {
  const auto rig = shipped_rig();
  Capture capture = make_capture(rig, 3, 20);
  auto& xy = capture.buses[0];
  const auto at = static_cast<std::ptrdiff_t>(index_of(xy, 0x080, 10)) + 1;
  xy.insert(xy.begin() + at, frame(0x201, 6));  // a second RPDO in cycle 11
  xy.insert(xy.begin() + at, frame(0x081, 8));  // EMCY of node 1
  xy.insert(xy.begin() + at, frame(0x000, 2));  // NMT after the first SYNC
  xy.insert(xy.begin() + at, frame(0x3FF, 2));  // nobody's
  const Report report = check(rig, capture.buses, 20);
  EXPECT_EQ(report.error_count, 4u);
  EXPECT_TRUE(names(report, "0x201 2 times, expected 1"));
  EXPECT_TRUE(names(report, "unexpected frame 0x081"));
  EXPECT_TRUE(names(report, "unexpected frame 0x000 (NMT)"));
  EXPECT_TRUE(names(report, "unexpected frame 0x3FF"));
}

TEST(CandumpCapture, TheArmStateMustCarryItsCyclesCounter) {
  const auto rig = shipped_rig();
  Capture capture = make_capture(rig, 3, 20);
  auto& slave = capture.buses[4];
  slave[index_of(slave, 0x18A, 12)].data[0] = 12;  // cycle 13 answering SYNC 12
  const Report report = check(rig, capture.buses, 20);
  EXPECT_TRUE(names(report, "answers SYNC 12, expected 13")) << report.errors[0];
}

TEST(CandumpCapture, ABringupAnswerLeftForTheRunIsNamed) {
  const auto rig = shipped_rig();
  Capture capture = make_capture(rig, 3, 20);
  auto& slave = capture.buses[4];
  // The F/T sample answering the bring-up's last SYNC arrives after the run's first SYNC.
  const std::size_t first = index_of(slave, 0x001, 2);
  const Frame a = slave[first];
  const Frame b = slave[first + 1];
  slave.erase(slave.begin() + static_cast<std::ptrdiff_t>(first),
              slave.begin() + static_cast<std::ptrdiff_t>(first) + 2);
  const auto run = static_cast<std::ptrdiff_t>(index_of(slave, 0x080, 3)) + 1;
  slave.insert(slave.begin() + run, b);
  slave.insert(slave.begin() + run, a);
  const Report report = check(rig, capture.buses, 20);
  EXPECT_TRUE(names(report, "answered 2 of the bring-up's 3 SYNCs")) << report.errors[0];
  EXPECT_TRUE(names(report, "cycle 4 (SYNC 4, run)"));
}

TEST(CandumpCapture, AWrongLengthTheArmCommandInTheBringupAndASyncGapAreNamed) {
  const auto rig = shipped_rig();
  Capture capture = make_capture(rig, 3, 20);
  auto& slave = capture.buses[4];
  slave[index_of(slave, 0x001, 5)].len = 6;
  slave.insert(slave.begin() + static_cast<std::ptrdiff_t>(index_of(slave, 0x080, 1)) + 1,
               frame(0x20A, 20, true));
  capture.buses[1][index_of(capture.buses[1], 0x080, 15)].data[0] = 17;
  const Report report = check(rig, capture.buses, 20);
  EXPECT_TRUE(names(report, "6 bytes, the layout says 8"));
  EXPECT_TRUE(names(report, "cycle 2 (SYNC 2, bring-up)"));
  EXPECT_TRUE(names(report, "0x20A 1 times, expected 0"));
  EXPECT_TRUE(names(report, "bus hexa-a, SYNC 16: counter 17 (1 bytes), expected 1 byte 16"));
}

TEST(CandumpCapture, RunCyclesBeyondTheCaptureAreAnError) {
  const auto rig = shipped_rig();
  const Capture capture = make_capture(rig, 3, 20);
  const Report report = check(rig, capture.buses, 23);
  EXPECT_TRUE(names(report, "23 SYNCs, expected the run's 23 after a bring-up of at least one"));
}

}  // namespace
}  // namespace moth::test::candump
