// The generated wire types without a DDS domain: their registered names, their serialised bytes
// (Cyclone's own CDR writer driven by the generated ops), and the QoS profiles' contents.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "builtin_interfaces/msg/Time.h"
#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "diagnostic_msgs/msg/DiagnosticStatus.h"
#include "diagnostic_msgs/msg/KeyValue.h"
#include "geometry_msgs/msg/Point.h"
#include "geometry_msgs/msg/Pose.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/Quaternion.h"
#include "geometry_msgs/msg/Twist.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "geometry_msgs/msg/Vector3.h"
#include "geometry_msgs/msg/Wrench.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/dds/qos.h"
#include "moth_msgs/msg/CycleStats.h"
#include "moth_msgs/msg/ExecutiveState.h"
#include "sensor_msgs/msg/JointState.h"
#include "std_msgs/msg/Header.h"
#include "wrench_stamped_bytes.h"

namespace moth::hil::dds {
namespace {

// rmw_cyclonedds matches a ROS type by this exact string: <pkg>::msg::dds_::<Type>_.
TEST(DdsWireTypes, TypeNamesAreTheRos2Ones) {
  EXPECT_STREQ(builtin_interfaces_msg_dds__Time__desc.m_typename,
               "builtin_interfaces::msg::dds_::Time_");
  EXPECT_STREQ(std_msgs_msg_dds__Header__desc.m_typename, "std_msgs::msg::dds_::Header_");
  EXPECT_STREQ(geometry_msgs_msg_dds__Vector3__desc.m_typename,
               "geometry_msgs::msg::dds_::Vector3_");
  EXPECT_STREQ(geometry_msgs_msg_dds__Point__desc.m_typename, "geometry_msgs::msg::dds_::Point_");
  EXPECT_STREQ(geometry_msgs_msg_dds__Quaternion__desc.m_typename,
               "geometry_msgs::msg::dds_::Quaternion_");
  EXPECT_STREQ(geometry_msgs_msg_dds__Pose__desc.m_typename, "geometry_msgs::msg::dds_::Pose_");
  EXPECT_STREQ(geometry_msgs_msg_dds__Twist__desc.m_typename, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(geometry_msgs_msg_dds__Wrench__desc.m_typename, "geometry_msgs::msg::dds_::Wrench_");
  EXPECT_STREQ(geometry_msgs_msg_dds__PoseStamped__desc.m_typename,
               "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_STREQ(geometry_msgs_msg_dds__TwistStamped__desc.m_typename,
               "geometry_msgs::msg::dds_::TwistStamped_");
  EXPECT_STREQ(geometry_msgs_msg_dds__WrenchStamped__desc.m_typename,
               "geometry_msgs::msg::dds_::WrenchStamped_");
  EXPECT_STREQ(sensor_msgs_msg_dds__JointState__desc.m_typename,
               "sensor_msgs::msg::dds_::JointState_");
  EXPECT_STREQ(diagnostic_msgs_msg_dds__KeyValue__desc.m_typename,
               "diagnostic_msgs::msg::dds_::KeyValue_");
  EXPECT_STREQ(diagnostic_msgs_msg_dds__DiagnosticStatus__desc.m_typename,
               "diagnostic_msgs::msg::dds_::DiagnosticStatus_");
  EXPECT_STREQ(diagnostic_msgs_msg_dds__DiagnosticArray__desc.m_typename,
               "diagnostic_msgs::msg::dds_::DiagnosticArray_");
  EXPECT_STREQ(moth_msgs_msg_dds__CycleStats__desc.m_typename, "moth_msgs::msg::dds_::CycleStats_");
  EXPECT_STREQ(moth_msgs_msg_dds__ExecutiveState__desc.m_typename,
               "moth_msgs::msg::dds_::ExecutiveState_");
}

// ROS topics carry no key: every sample is the one instance, so KEEP_LAST 1 keeps the newest.
TEST(DdsWireTypes, TypesAreKeyless) {
  EXPECT_EQ(geometry_msgs_msg_dds__WrenchStamped__desc.m_nkeys, 0u);
  EXPECT_EQ(sensor_msgs_msg_dds__JointState__desc.m_nkeys, 0u);
  EXPECT_EQ(diagnostic_msgs_msg_dds__DiagnosticArray__desc.m_nkeys, 0u);
  EXPECT_EQ(moth_msgs_msg_dds__CycleStats__desc.m_nkeys, 0u);
  EXPECT_EQ(moth_msgs_msg_dds__ExecutiveState__desc.m_nkeys, 0u);
}

// The body (no encapsulation header: that is added by the serdata, see loopback_test.cc).
TEST(DdsWireTypes, WrenchStampedBodyIsHandComputedXcdr1) {
  constexpr uint32_t kXcdr1 = 1;  // the stream's XCDR version (Cyclone's CDR_ENC_VERSION_1)
  dds_ostreamLE_t os;
  dds_ostream_init(&os.x, 0, kXcdr1);
  const auto sample = test::sample_wrench_stamped();
  dds_stream_writeLE(&os, reinterpret_cast<const char*>(&sample),
                     geometry_msgs_msg_dds__WrenchStamped__desc.m_ops);
  const std::vector<uint8_t> body(os.x.m_buffer, os.x.m_buffer + os.x.m_index);
  dds_ostream_fini(&os.x);
  EXPECT_EQ(body,
            std::vector<uint8_t>(test::kWrenchStampedBody.begin(), test::kWrenchStampedBody.end()));
}

void expect_xcdr1_only(const dds_qos_t* qos) {
  uint32_t n = 0;
  dds_data_representation_id_t* values = nullptr;
  ASSERT_TRUE(dds_qget_data_representation(qos, &n, &values));
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(values[0], DDS_DATA_REPRESENTATION_XCDR1);
  dds_free(values);
}

TEST(DdsQos, StateStreamIsBestEffortKeepLast1Volatile) {
  const UniqueQos qos(state_stream_qos());
  dds_reliability_kind_t reliability{};
  dds_duration_t blocking{};
  ASSERT_TRUE(dds_qget_reliability(qos.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_BEST_EFFORT);
  dds_history_kind_t history{};
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(qos.get(), &history, &depth));
  EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 1);
  dds_durability_kind_t durability{};
  ASSERT_TRUE(dds_qget_durability(qos.get(), &durability));
  EXPECT_EQ(durability, DDS_DURABILITY_VOLATILE);
  expect_xcdr1_only(qos.get());
}

TEST(DdsQos, StatusIsReliableTransientLocal) {
  const UniqueQos qos(status_qos(8));
  dds_reliability_kind_t reliability{};
  dds_duration_t blocking{};
  ASSERT_TRUE(dds_qget_reliability(qos.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);
  dds_history_kind_t history{};
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(qos.get(), &history, &depth));
  EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 8);
  dds_durability_kind_t durability{};
  ASSERT_TRUE(dds_qget_durability(qos.get(), &durability));
  EXPECT_EQ(durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  expect_xcdr1_only(qos.get());
}

TEST(DdsQos, StatusRejectsAnEmptyHistory) {
  try {
    (void)status_qos(0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "status_qos: history_depth: expected >= 1, got 0");
  }
}

}  // namespace
}  // namespace moth::hil::dds
