// moth operator in a real terminal: tmux runs it in a detached session (its own server socket),
// send-keys presses arrow keys, a DDS reader in this process receives the published force, a
// DDS writer publishes a slave state, and capture-pane reads the screen.
#include <dds/dds.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "../record/dds_test_support.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/dds/qos.h"
#include "tools/operator/topics.h"

#if defined(__SANITIZE_THREAD__)
extern "C" const char* __tsan_default_suppressions() { return "race:libddsc.so\n"; }
#endif

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  pclose(pipe);
  return output;
}

std::string dds(const char* ros) { return std::string("rt") + ros; }

class MothOperator : public ::testing::Test {
 protected:
  void SetUp() override {
    moth::test::use_loopback_config();
    dir_ = fs::temp_directory_path() / ("moth-operator-test-" + std::to_string(getpid()));
    fs::create_directories(dir_);
    socket_ = "moth-operator-test-" + std::to_string(getpid());
    participant_ = dds_create_participant(moth::test::test_domain_id(), nullptr, nullptr);
    ASSERT_GT(participant_, 0);
    moth::hil::dds::UniqueQos stream(moth::hil::dds::state_stream_qos());
    auto topic = [&](const dds_topic_descriptor_t& d, const char* ros) {
      return dds_create_topic(participant_, &d, dds(ros).c_str(), nullptr, nullptr);
    };
    // Reliable, so the zero force the console leaves on quitting cannot be lost.
    moth::hil::dds::UniqueQos reliable(moth::hil::dds::state_stream_qos());
    dds_qset_reliability(reliable.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    force_ = dds_create_reader(
        participant_,
        topic(geometry_msgs_msg_dds__WrenchStamped__desc, moth::tools::op::kOperatorWrenchTopic),
        reliable.get(), nullptr);
    pose_ = dds_create_writer(
        participant_,
        topic(geometry_msgs_msg_dds__PoseStamped__desc, moth::tools::op::kSlavePoseTopic),
        stream.get(), nullptr);
    twist_ = dds_create_writer(
        participant_,
        topic(geometry_msgs_msg_dds__TwistStamped__desc, moth::tools::op::kSlaveTwistTopic),
        stream.get(), nullptr);
    wrench_ = dds_create_writer(
        participant_,
        topic(geometry_msgs_msg_dds__WrenchStamped__desc, moth::tools::op::kSlaveWrenchTopic),
        stream.get(), nullptr);
    ASSERT_GT(force_, 0);
    ASSERT_GT(pose_, 0);
    ASSERT_GT(twist_, 0);
    ASSERT_GT(wrench_, 0);
    // The slave state, as a run would publish it, at 50 Hz for the whole test.
    publisher_ = std::thread([this] {
      while (!stop_.load()) {
        geometry_msgs_msg_dds__PoseStamped_ p{};
        p.header.stamp.sec = 17;
        p.header.frame_id = const_cast<char*>("world");
        p.pose.position.x = 0.123456;
        p.pose.position.y = -0.5;
        p.pose.orientation.w = 1.0;
        dds_write(pose_, &p);
        geometry_msgs_msg_dds__TwistStamped_ t{};
        t.header.frame_id = const_cast<char*>("world");
        t.twist.linear.x = 0.0101;
        dds_write(twist_, &t);
        geometry_msgs_msg_dds__WrenchStamped_ w{};
        w.header.frame_id = const_cast<char*>("world");
        w.wrench.force.x = 12.5;
        w.wrench.torque.z = -0.25;
        dds_write(wrench_, &w);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });
  }
  void TearDown() override {
    stop_.store(true);
    if (publisher_.joinable()) publisher_.join();
    shell("tmux -L " + socket_ + " kill-server");
    if (participant_ > 0) dds_delete(participant_);
    fs::remove_all(dir_);
  }

  void start_console() {
    // The script carries the environment: a tmux server started by this test gets it anyway,
    // but this does not depend on that.
    const std::string script = (dir_ / "console.sh").string();
    std::ofstream(script) << "#!/bin/sh\nexport CYCLONEDDS_URI='" << moth::test::kLoopbackConfig
                          << "'\nexec " << MOTH_EXE << " operator --domain "
                          << moth::test::test_domain_id() << " 2> " << dir_.string()
                          << "/console.err\n";
    fs::permissions(script, fs::perms::owner_all);
    shell("tmux -L " + socket_ + " new-session -d -s op -x 160 -y 30 " + script);
  }
  void keys(const std::string& k) { shell("tmux -L " + socket_ + " send-keys -t op " + k); }
  std::string screen() { return shell("tmux -L " + socket_ + " capture-pane -p -t op"); }

  // The latest force the console published (x, y, z), or false when none arrived.
  bool latest_force(double f[3]) {
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    const int n = dds_take(force_, samples, infos, 8, 8);
    bool got = false;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* m = static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[i]);
      last_[0] = m->wrench.force.x, last_[1] = m->wrench.force.y, last_[2] = m->wrench.force.z;
      got = true;
    }
    if (n > 0) dds_return_loan(force_, samples, n);
    seen_ = seen_ || got;
    for (int i = 0; i < 3; ++i) f[i] = last_[i];
    return seen_;
  }
  bool force_becomes(double x, double y, double z) {
    return moth::test::wait_until([&] {
      double f[3];
      return latest_force(f) && f[0] == x && f[1] == y && f[2] == z;
    });
  }

  fs::path dir_;
  std::string socket_;
  dds_entity_t participant_ = 0, force_ = 0, pose_ = 0, twist_ = 0, wrench_ = 0;
  std::thread publisher_;
  std::atomic<bool> stop_{false};
  double last_[3] = {};
  bool seen_ = false;
};

TEST_F(MothOperator, ArrowKeysChangeThePublishedForceAndTheSlaveStateIsShown) {
  start_console();
  // The console publishes its (zero) force periodically, so this is also the discovery wait.
  ASSERT_TRUE(force_becomes(0.0, 0.0, 0.0)) << "no force from the console\n" << screen();
  keys("Right Right S-Right");  // 0.5 + 0.5 + 5 N
  ASSERT_TRUE(force_becomes(6.0, 0.0, 0.0)) << screen();
  keys("S-Left Up PPage");  // x 1.0, y 0.5, z 0.5
  ASSERT_TRUE(force_becomes(1.0, 0.5, 0.5)) << screen();
  // The console discovers the three slave topics independently (a loaded machine can take a
  // while for each): wait until every readout is on the screen, then check what it says.
  const char* const expected[] = {
      "commanded force   x    +1.00 N   y    +0.50 N   z    +0.50 N",
      "pose    x   +0.123456 m    y   -0.500000 m",
      "twist   x   +0.010100 m/s",
      "wrench  x  +12.500000 N",
      "-0.250000 Nm",  // torque z
      "stamp 17.000 s",
  };
  std::string s;
  const bool all_shown = moth::test::wait_until([&] {
    s = screen();
    for (const char* e : expected) {
      if (s.find(e) == std::string::npos) return false;
    }
    return true;
  });
  for (const char* e : expected) EXPECT_THAT(s, HasSubstr(e));
  ASSERT_TRUE(all_shown);
  keys("Space");
  ASSERT_TRUE(force_becomes(0.0, 0.0, 0.0)) << screen();
  keys("Right q");  // quitting leaves a zero force behind, not the last command
  ASSERT_TRUE(moth::test::wait_until([&] {
    return shell("tmux -L " + socket_ + " has-session -t op").find("can't find") !=
               std::string::npos ||
           shell("tmux -L " + socket_ + " list-sessions").find("op:") == std::string::npos;
  })) << "the console did not quit on q";
  ASSERT_TRUE(force_becomes(0.0, 0.0, 0.0));
}

}  // namespace
