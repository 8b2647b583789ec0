#include "hil/dds/topic_names.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace moth::hil::dds {
namespace {

TEST(DdsTopicName, RosNameGetsTheRtPrefix) {
  EXPECT_EQ(dds_topic_name("/moth/hil/wrench"), "rt/moth/hil/wrench");
  EXPECT_EQ(dds_topic_name("/a"), "rt/a");
  EXPECT_EQ(dds_topic_name("/_x/y_2/Z"), "rt/_x/y_2/Z");
}

TEST(DdsTopicName, ValidNamesHaveNoError) {
  EXPECT_EQ(ros_topic_name_error("/moth/hil/cycle_stats"), std::nullopt);
  EXPECT_EQ(ros_topic_name_error("/diagnostics"), std::nullopt);
}

TEST(DdsTopicName, EachRuleHasItsMessage) {
  EXPECT_EQ(ros_topic_name_error(""),
            "ros topic name \"\": expected a name starting with '/', got nothing");
  EXPECT_EQ(ros_topic_name_error("moth/x"),
            "ros topic name \"moth/x\": col 1: expected '/' (a fully qualified name), got 'm'");
  EXPECT_EQ(ros_topic_name_error("/"),
            "ros topic name \"/\": col 2: expected a token after '/', got end of name");
  EXPECT_EQ(ros_topic_name_error("/moth//x"),
            "ros topic name \"/moth//x\": col 7: expected a token (letter, digit or '_'), got '/'");
  EXPECT_EQ(ros_topic_name_error("/moth/"),
            "ros topic name \"/moth/\": col 6: expected a token after '/', got end of name");
  EXPECT_EQ(ros_topic_name_error("/moth/1x"),
            "ros topic name \"/moth/1x\": col 7: expected a token starting with a letter or '_', "
            "got '1'");
  EXPECT_EQ(ros_topic_name_error("/mo-th"),
            "ros topic name \"/mo-th\": col 4: expected a letter, digit, '_' or '/', got '-'");
  EXPECT_EQ(
      ros_topic_name_error("/mo th"),
      "ros topic name \"/mo th\": col 4: expected a letter, digit, '_' or '/', got byte 0x20");
}

TEST(DdsTopicName, InvalidNameThrowsTheSameMessage) {
  try {
    (void)dds_topic_name("/moth/hil/");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), ros_topic_name_error("/moth/hil/")->c_str());
  }
}

}  // namespace
}  // namespace moth::hil::dds
