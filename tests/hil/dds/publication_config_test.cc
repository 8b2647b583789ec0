// The publication table (config/dds/topics.yaml) and the operator input's judgement, without a
// DDS domain.
#include "hil/dds/publication_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hil/config/reader.h"
#include "hil/dds/operator_input.h"
#include "hil/dds/type_support.h"

namespace moth::hil::dds {
namespace {

TEST(DdsPublicationConfig, ShippedTableReadsAndNamesTheHilTopics) {
  const PublicationConfig config = default_publication_config();
  ASSERT_GE(config.topics.size(), 10u);
  const TopicSpec& wrench = config.topics[0];
  EXPECT_EQ(wrench.ros_name, "/moth/hil/wrench");
  EXPECT_EQ(wrench.kind, MessageKind::kWrenchStamped);
  EXPECT_EQ(wrench.rate_hz, 0.0);  // every row: 1 kHz
  EXPECT_EQ(wrench.signals(), (std::vector<std::string>{"f_s_x_N", "f_s_y_N", "f_s_z_N",
                                                        "f_s_tx_Nm", "f_s_ty_Nm", "f_s_tz_Nm"}));
  EXPECT_EQ(config.status.cycle_stats_hz, 10.0);
  EXPECT_EQ(config.operator_input.ros_name, "/moth/operator/wrench");
  EXPECT_EQ(config.operator_input.max_force_N, 100.0);
  EXPECT_EQ(config.operator_input.stale_timeout_s, 0.5);
}

TEST(DdsPublicationConfig, AxesAreSignalsOrConstants) {
  const PublicationConfig config = parse_publication_config(
      "topics:\n"
      "  - name: /a/w\n"
      "    type: geometry_msgs/WrenchStamped\n"
      "    rate_hz: 100\n"
      "    force: {x: fx_N, z: -9.81}\n"
      "  - name: /a/j\n"
      "    type: sensor_msgs/JointState\n"
      "    joints:\n"
      "      - {name: q1, position: q1_rad, velocity: 0.5}\n",
      "t.yaml");
  ASSERT_EQ(config.topics.size(), 2u);
  const TopicSpec& w = config.topics[0];
  EXPECT_EQ(w.axes[0].signal, "fx_N");
  EXPECT_TRUE(w.axes[1].signal.empty());
  EXPECT_EQ(w.axes[1].constant, 0.0);
  EXPECT_TRUE(w.axes[2].signal.empty());
  EXPECT_EQ(w.axes[2].constant, -9.81);
  EXPECT_EQ(w.rate_hz, 100.0);
  EXPECT_EQ(config.topics[1].joints.at(0).velocity.constant, 0.5);
  EXPECT_EQ(config.topics[1].signals(), std::vector<std::string>{"q1_rad"});
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_publication_config(text, "t.yaml");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DdsPublicationConfig, BadEntriesAreErrorsWithTheirPlace) {
  EXPECT_THAT(error_of("topics:\n  - name: /a\n    type: geometry_msgs/WrenchStamped\n"
                       "    force: {x: f}\n    forse: {x: g}\n"),
              ::testing::AllOf(::testing::HasSubstr("t.yaml:5:5:"),
                               ::testing::HasSubstr("unknown key 'forse'")));
  EXPECT_THAT(error_of("topics:\n  - name: /a\n    type: geometry_msgs/Wrench\n"),
              ::testing::HasSubstr("topics[0].type: expected one of"));
  EXPECT_THAT(error_of("topics:\n  - name: a/b\n    type: geometry_msgs/WrenchStamped\n"
                       "    force: {x: f}\n"),
              ::testing::HasSubstr("expected '/' (a fully qualified name)"));
  EXPECT_THAT(error_of("topics:\n  - name: /a\n    type: geometry_msgs/PoseStamped\n"),
              ::testing::HasSubstr("expected at least one field for geometry_msgs/PoseStamped"));
  EXPECT_THAT(error_of("topics:\n  - {name: /a, type: geometry_msgs/TwistStamped, linear: {x: v}}\n"
                       "  - {name: /a, type: geometry_msgs/TwistStamped, linear: {x: w}}\n"),
              ::testing::HasSubstr("topic /a is listed twice"));
  EXPECT_THAT(error_of("operator: {max_force_N: -1}\n"),
              ::testing::HasSubstr("operator.max_force_N: expected a positive number"));
}

TEST(DdsOperatorJudge, FiniteWithinBoundsWhileArmedOrRunning) {
  const OperatorInputConfig limits;  // 100 N, 20 Nm
  std::string why;
  const double ok[6] = {60, 0, 79.9, 0, 0, 19.99};  // |f| = 99.9 N
  EXPECT_EQ(judge_operator_wrench(ok, rt::State::kArmed, limits, &why), OperatorVerdict::kAccepted);
  EXPECT_EQ(judge_operator_wrench(ok, rt::State::kRunning, limits, &why),
            OperatorVerdict::kAccepted);

  const double nan[6] = {0, std::nan(""), 0, 0, 0, 0};
  EXPECT_EQ(judge_operator_wrench(nan, rt::State::kRunning, limits, &why),
            OperatorVerdict::kNotFinite);
  EXPECT_EQ(why, "force.y is nan");
  const double inf[6] = {0, 0, 0, 0, 0, -std::numeric_limits<double>::infinity()};
  EXPECT_EQ(judge_operator_wrench(inf, rt::State::kRunning, limits, &why),
            OperatorVerdict::kNotFinite);
  EXPECT_EQ(why, "torque.z is -inf");

  const double big_force[6] = {60, 0, 80.1, 0, 0, 0};  // |f| = 100.08 N
  EXPECT_EQ(judge_operator_wrench(big_force, rt::State::kRunning, limits, &why),
            OperatorVerdict::kOutOfBounds);
  EXPECT_EQ(why, "|force| = 100.08 N > 100 N");
  const double big_torque[6] = {0, 0, 0, 12, 16.1, 0};
  EXPECT_EQ(judge_operator_wrench(big_torque, rt::State::kRunning, limits, &why),
            OperatorVerdict::kOutOfBounds);

  for (rt::State s :
       {rt::State::kConfigured, rt::State::kStopping, rt::State::kStopped, rt::State::kFault}) {
    EXPECT_EQ(judge_operator_wrench(ok, s, limits, &why), OperatorVerdict::kNotArmed)
        << rt::to_string(s);
  }
  EXPECT_EQ(why, "the executive is fault");
  // A bad value is reported as bad even while unarmed (the more useful reason).
  EXPECT_EQ(judge_operator_wrench(nan, rt::State::kStopped, limits, nullptr),
            OperatorVerdict::kNotFinite);
}

TEST(DdsTypeSupport, RosSpellings) {
  EXPECT_EQ(ros_type_of("geometry_msgs::msg::dds_::WrenchStamped_"),
            "geometry_msgs/msg/WrenchStamped");
  EXPECT_EQ(ros_type_of("DDSPerf::KS"), "DDSPerf::KS");
  EXPECT_EQ(ros_topic_of("rt/moth/hil/wrench"), "/moth/hil/wrench");
  EXPECT_EQ(ros_topic_of("DCPSParticipant"), "DCPSParticipant");
  ASSERT_NE(find_type_support("moth_msgs::msg::dds_::OperatorInputStatus_"), nullptr);
  EXPECT_EQ(find_type_support("geometry_msgs::msg::dds_::Wrench_"), nullptr);
  EXPECT_EQ(known_types().size(), 8u);
}

}  // namespace
}  // namespace moth::hil::dds
