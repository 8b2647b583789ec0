// The .msg side of the recorder: DDS to ROS type names, the ros2msg schema text MCAP carries,
// and the CDR walk that turns received bytes into CSV columns, on hand-made bytes.
#include "tools/record/ros2msg.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/record/csv_topic_writer.h"
#include "tools/record/msg_table.h"

namespace moth::tools::record {
namespace {

using ::testing::HasSubstr;

TEST(Ros2Msg, DdsTypeNamesMapToRosNames) {
  EXPECT_EQ(ros_type_from_dds("geometry_msgs::msg::dds_::WrenchStamped_"),
            "geometry_msgs/msg/WrenchStamped");
  EXPECT_EQ(ros_type_from_dds("moth_msgs::msg::dds_::CycleStats_"), "moth_msgs/msg/CycleStats");
  EXPECT_FALSE(ros_type_from_dds("WrenchStamped"));
  EXPECT_FALSE(ros_type_from_dds("a::b::msg::dds_::T_"));
  EXPECT_FALSE(ros_type_from_dds("geometry_msgs::msg::dds_::Wrench"));  // no trailing _
}

TEST(Ros2Msg, EveryPublishedTypeHasItsDefinitionAndDependencies) {
  for (const char* t : {"geometry_msgs/msg/WrenchStamped", "geometry_msgs/msg/PoseStamped",
                        "geometry_msgs/msg/TwistStamped", "sensor_msgs/msg/JointState",
                        "diagnostic_msgs/msg/DiagnosticArray", "moth_msgs/msg/CycleStats",
                        "moth_msgs/msg/ExecutiveState"}) {
    EXPECT_TRUE(has_msg_definition(t)) << t;
  }
  EXPECT_FALSE(has_msg_definition("geometry_msgs/msg/Accel"));
}

TEST(Ros2Msg, SchemaTextIsTheMsgThenEachDependencyOnce) {
  const std::string s = ros2msg_schema("geometry_msgs/msg/WrenchStamped");
  const std::string sep = std::string(80, '=') + "\nMSG: ";
  EXPECT_EQ(s.rfind("std_msgs/Header header\nWrench wrench\n", 0), 0u) << s;
  for (const char* dep : {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Wrench",
                          "geometry_msgs/Vector3"}) {
    const std::string marker = sep + dep + "\n";
    const auto at = s.find(marker);
    EXPECT_NE(at, std::string::npos) << dep << "\n" << s;
    EXPECT_EQ(s.find(marker, at + 1), std::string::npos) << dep << " twice";
  }
}

TEST(Ros2Msg, MothMsgsTextIsTheShippedFile) {
  // hil/dds/msg is what a ROS user copies into a package; the recording must carry the same.
  EXPECT_THAT(msg_texts().at("moth_msgs/msg/CycleStats"), HasSubstr("uint64 rows_lost"));
  EXPECT_THAT(msg_texts().at("moth_msgs/msg/ExecutiveState"), HasSubstr("string fault"));
}

// A WrenchStamped laid out by hand: header 00 01 00 00; sec, nanosec; frame_id "w" (length 2
// with its NUL); padding to 8 from the body start; six doubles.
std::vector<uint8_t> wrench_bytes(double fx) {
  std::vector<uint8_t> b = {0x00, 0x01, 0x00, 0x00};
  auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
  };
  u32(static_cast<uint32_t>(-5));  // sec = -5
  u32(250);                        // nanosec
  u32(2);
  b.push_back('w');
  b.push_back(0);
  while ((b.size() - 4) % 8 != 0) b.push_back(0xEE);  // body offset 14 -> 16
  for (double d : {fx, 2.0, 3.0, 0.0, 0.0, -1.5}) {
    uint8_t raw[8];
    std::memcpy(raw, &d, 8);
    b.insert(b.end(), raw, raw + 8);
  }
  return b;
}

TEST(Ros2Msg, FlattensHandLaidOutCdr) {
  const auto flat = flatten_cdr("geometry_msgs/msg/WrenchStamped", wrench_bytes(1.25));
  ASSERT_EQ(flat.size(), 9u);
  EXPECT_EQ(flat[0], (std::pair<std::string, std::string>{"header.stamp.sec", "-5"}));
  EXPECT_EQ(flat[1].second, "250");
  EXPECT_EQ(flat[2], (std::pair<std::string, std::string>{"header.frame_id", "w"}));
  EXPECT_EQ(flat[3], (std::pair<std::string, std::string>{"wrench.force.x", "1.25"}));
  EXPECT_EQ(flat[8], (std::pair<std::string, std::string>{"wrench.torque.z", "-1.5"}));
}

TEST(Ros2Msg, TruncatedOrForeignBytesAreRefusedWithTheOffset) {
  auto b = wrench_bytes(1.0);
  b.resize(b.size() - 3);
  try {
    flatten_cdr("geometry_msgs/msg/WrenchStamped", b);
    FAIL() << "truncated sample accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("geometry_msgs/msg/WrenchStamped: CDR byte 60"));
  }
  b = wrench_bytes(1.0);
  b[1] = 0x07;  // XCDR2 / other encapsulation
  EXPECT_THROW(flatten_cdr("geometry_msgs/msg/WrenchStamped", b), std::invalid_argument);
  EXPECT_THROW(flatten_cdr("no_msgs/msg/Nothing", wrench_bytes(1.0)), std::invalid_argument);
}

TEST(Ros2Msg, CsvFileNamesComeFromTheTopic) {
  EXPECT_EQ(csv_file_name("/moth/hil/wrench"), "moth_hil_wrench.csv");
}

}  // namespace
}  // namespace moth::tools::record
