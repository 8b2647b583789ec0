// moth record end to end: a publisher in this process (its own participant, the idlc types) with
// known values, `moth record` as a child process, and the MCAP file read back by independent
// readers (tests/tools/record/read_mcap.cjs: @mcap/core and Foxglove's ros2msg CDR decoder,
// installed with npm into the build tree on first use).
#include <dds/dds.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dds_test_support.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/dds/qos.h"
#include "moth_msgs/msg/ExecutiveState.h"
#include "sensor_msgs/msg/JointState.h"

#if defined(__SANITIZE_THREAD__)
// libddsc is not built with TSan; its threads synchronise through atomics TSan does not see.
extern "C" const char* __tsan_default_suppressions() { return "race:libddsc.so\n"; }
#endif

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr int kWrenchSamples = 200;
constexpr const char* kWrench = "/moth/test/wrench";
constexpr const char* kJoints = "/moth/test/joints";
constexpr const char* kState = "/moth/test/state";

std::string shell(const std::string& command, int* status = nullptr) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int s = pclose(pipe);
  if (status != nullptr) *status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return output;
}

// The npm packages of the independent reader, pinned, installed once per build tree. The tests
// of this program run in parallel (ctest -j): the install holds a lock (flock, util-linux), so
// one installs and the others wait and find it done, instead of two npm runs writing one tree.
// "Done" is a marker written after npm has finished: npm extracts packages in parallel, so a
// package's own file can exist while another package is still being written.
std::string node_modules() {
  const std::string dir = std::string(MOTH_BINARY_DIR) + "/tests/node";
  const std::string marker = dir + "/.installed-mcap-2.2.2-rosmsg-5.0.5-rosmsg2-3.1.0";
  if (!fs::exists(marker)) {
    fs::create_directories(dir);
    int status = 0;
    const std::string log = shell(
        "flock " + dir + "/.install.lock sh -c 'test -f " + marker +
            " || { npm install --no-audit --no-fund --no-save --prefix " + dir +
            " @mcap/core@2.2.2 @foxglove/rosmsg@5.0.5 @foxglove/rosmsg2-serialization@3.1.0 && "
            "touch " +
            marker + "; }'",
        &status);
    EXPECT_EQ(status, 0) << "npm install of the MCAP reader failed:\n" << log;
  }
  return dir + "/node_modules";
}

std::map<std::string, std::string> read_back(const std::string& mcap) {
  int status = 0;
  const std::string output =
      shell("NODE_PATH=" + node_modules() + " node " + std::string(MOTH_SOURCE_DIR) +
                "/tests/tools/record/read_mcap.cjs " + mcap,
            &status);
  EXPECT_EQ(status, 0) << output;
  std::map<std::string, std::string> facts;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    const auto tab = line.find('\t');
    if (tab != std::string::npos) facts[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return facts;
}

std::string hex(const std::vector<uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (uint8_t b : bytes) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class MothRecord : public ::testing::Test {
 protected:
  void SetUp() override {
    moth::test::use_loopback_config();
    dir_ = fs::temp_directory_path() / ("moth-record-test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    participant_ = dds_create_participant(moth::test::test_domain_id(), nullptr, nullptr);
    ASSERT_GT(participant_, 0) << dds_strretcode(participant_);
    moth::hil::dds::UniqueQos stream(moth::hil::dds::state_stream_qos());
    moth::hil::dds::UniqueQos status(moth::hil::dds::status_qos(1));
    wrench_topic_ = dds_create_topic(participant_, &geometry_msgs_msg_dds__WrenchStamped__desc,
                                     "rt/moth/test/wrench", nullptr, nullptr);
    wrench_ = dds_create_writer(participant_, wrench_topic_, stream.get(), nullptr);
    joints_ =
        dds_create_writer(participant_,
                          dds_create_topic(participant_, &sensor_msgs_msg_dds__JointState__desc,
                                           "rt/moth/test/joints", nullptr, nullptr),
                          stream.get(), nullptr);
    state_ =
        dds_create_writer(participant_,
                          dds_create_topic(participant_, &moth_msgs_msg_dds__ExecutiveState__desc,
                                           "rt/moth/test/state", nullptr, nullptr),
                          status.get(), nullptr);
    ASSERT_GT(wrench_, 0);
    ASSERT_GT(joints_, 0);
    ASSERT_GT(state_, 0);
  }
  void TearDown() override {
    if (participant_ > 0) dds_delete(participant_);
    fs::remove_all(dir_);
  }

  pid_t start_recorder(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {MOTH_EXE,   "record",
                                     "--mcap",   mcap(),
                                     "--domain", std::to_string(moth::test::test_domain_id())};
    args.insert(args.end(), extra.begin(), extra.end());
    return moth::test::spawn(args, (dir_ / "record.out").string());
  }
  std::string mcap() const { return (dir_ / "run.mcap").string(); }
  std::string recorder_output() const {
    std::ifstream in(dir_ / "record.out");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  static geometry_msgs_msg_dds__WrenchStamped_ wrench_sample(int i) {
    geometry_msgs_msg_dds__WrenchStamped_ m{};
    m.header.stamp.sec = 100 + i;
    m.header.stamp.nanosec = 1000u * static_cast<uint32_t>(i);
    m.header.frame_id = const_cast<char*>("ft_sensor");
    m.wrench.force.x = 0.5 * i;
    m.wrench.force.y = -1.0 * i;
    m.wrench.force.z = 0.25;
    m.wrench.torque.z = 1e-3 * i;
    return m;
  }

  // The plain-CDR bytes of wrench_sample(i), laid out by hand: encapsulation 00 01 00 00 (CDR,
  // little endian); sec, nanosec; frame_id as length (with NUL) and bytes; zero padding to a
  // multiple of 8 from the body start; the six doubles.
  static std::vector<uint8_t> expected_cdr(int i) {
    const auto m = wrench_sample(i);
    std::vector<uint8_t> b = {0x00, 0x01, 0x00, 0x00};
    auto u32 = [&](uint32_t v) {
      for (int k = 0; k < 4; ++k) b.push_back(static_cast<uint8_t>(v >> (8 * k)));
    };
    u32(static_cast<uint32_t>(m.header.stamp.sec));
    u32(m.header.stamp.nanosec);
    const std::string frame = m.header.frame_id;
    u32(static_cast<uint32_t>(frame.size() + 1));
    b.insert(b.end(), frame.begin(), frame.end());
    b.push_back(0);
    while ((b.size() - 4) % 8 != 0) b.push_back(0);
    for (double d : {m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x,
                     m.wrench.torque.y, m.wrench.torque.z}) {
      uint8_t raw[8];
      std::memcpy(raw, &d, 8);
      b.insert(b.end(), raw, raw + 8);
    }
    return b;
  }

  void publish_joints(int i) {
    char* names[3] = {const_cast<char*>("table_x"), const_cast<char*>("table_y"),
                      const_cast<char*>("hexa_z")};
    double position[3] = {0.1 * i, 0.2 * i, -0.3 * i};
    sensor_msgs_msg_dds__JointState_ m{};
    m.header.stamp.sec = 7;
    m.header.frame_id = const_cast<char*>("");
    m.name = {3, 3, names, false};
    m.position = {3, 3, position, false};
    ASSERT_EQ(dds_write(joints_, &m), DDS_RETCODE_OK);
  }

  fs::path dir_;
  dds_entity_t participant_ = 0, wrench_topic_ = 0, wrench_ = 0, joints_ = 0, state_ = 0;
};

TEST_F(MothRecord, McapRoundTripThroughAnIndependentReader) {
  // Written before the recorder starts: it must still arrive (RELIABLE, TRANSIENT_LOCAL).
  moth_msgs_msg_dds__ExecutiveState_ state{};
  state.header.stamp.sec = 42;
  state.header.frame_id = const_cast<char*>("");
  state.state = const_cast<char*>("running");
  state.fault = const_cast<char*>("");
  ASSERT_EQ(dds_write(state_, &state), DDS_RETCODE_OK);

  const pid_t recorder = start_recorder({"--csv", (dir_ / "csv").string()});
  ASSERT_GT(recorder, 0);
  ASSERT_TRUE(moth::test::wait_until([&] {
    return moth::test::matched_readers(wrench_) >= 1 && moth::test::matched_readers(joints_) >= 1 &&
           moth::test::matched_readers(state_) >= 1;
  })) << "the recorder did not subscribe to the three topics\n"
      << recorder_output();
  // Best-effort topics: a sample written before the reader matched would be gone for good, so
  // publication starts after matching; 1 ms apart, as moth publishes at 1 kHz.
  for (int i = 0; i < kWrenchSamples; ++i) {
    const auto m = wrench_sample(i);
    ASSERT_EQ(dds_write(wrench_, &m), DDS_RETCODE_OK);
    if (i < 3) publish_joints(i);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // in flight on loopback: < 1 ms
  ASSERT_EQ(kill(recorder, SIGINT), 0);  // Ctrl-C: the file must still be complete
  ASSERT_EQ(moth::test::wait_exit(recorder), 0) << recorder_output();
  EXPECT_THAT(recorder_output(), HasSubstr("recording /moth/test/wrench"));

  auto f = read_back(mcap());
  EXPECT_EQ(f["header.profile"], "ros2");
  EXPECT_EQ(f["stream.done"], "true");  // the streaming reader reached the trailing magic
  EXPECT_EQ(f["stream.Footer"], "1");
  EXPECT_EQ(f["stream.Statistics"], "1");
  EXPECT_EQ(f["stream.DataEnd"], "1");
  EXPECT_NE(f["stats.chunks"], "0");
  EXPECT_EQ(f["chunk_indexes"], f["stats.chunks"]);

  for (const char* type : {"geometry_msgs/msg/WrenchStamped", "sensor_msgs/msg/JointState",
                           "moth_msgs/msg/ExecutiveState"}) {
    EXPECT_EQ(f[std::string("schema.") + type + ".encoding"], "ros2msg") << type;
  }
  const std::map<std::string, std::string> types = {{kWrench, "geometry_msgs/msg/WrenchStamped"},
                                                    {kJoints, "sensor_msgs/msg/JointState"},
                                                    {kState, "moth_msgs/msg/ExecutiveState"}};
  for (const auto& [topic, type] : types) {
    EXPECT_EQ(f["channel." + topic + ".schema"], type);
    EXPECT_EQ(f["channel." + topic + ".encoding"], "cdr");
    EXPECT_EQ(f["sequence_ok." + topic], "true");
  }
  // rmw enum numbers: best effort 2 / volatile 2 for streams, reliable 1 / transient local 1.
  EXPECT_THAT(f[std::string("channel.") + kWrench + ".qos"], HasSubstr("reliability: 2"));
  EXPECT_THAT(f[std::string("channel.") + kWrench + ".qos"], HasSubstr("durability: 2"));
  EXPECT_THAT(f[std::string("channel.") + kWrench + ".qos"], HasSubstr("history: 1"));
  EXPECT_THAT(f[std::string("channel.") + kState + ".qos"], HasSubstr("reliability: 1"));
  EXPECT_THAT(f[std::string("channel.") + kState + ".qos"], HasSubstr("durability: 1"));

  // Every sample, on loopback; the summary's statistics agree with what is read back.
  EXPECT_EQ(f[std::string("count.") + kWrench], std::to_string(kWrenchSamples));
  EXPECT_EQ(f[std::string("count.") + kJoints], "3");
  EXPECT_EQ(f[std::string("count.") + kState], "1");
  EXPECT_EQ(f["stats.messages"], std::to_string(kWrenchSamples + 3 + 1));
  EXPECT_EQ(f[std::string("stats.count.") + kWrench], std::to_string(kWrenchSamples));

  // The bytes are the writer's CDR, untouched, and decode to the values written.
  EXPECT_EQ(f[std::string("first_hex.") + kWrench], hex(expected_cdr(0)));
  const std::string last = std::string("last.") + kWrench;
  EXPECT_EQ(f[last + ".header.stamp.sec"], std::to_string(100 + kWrenchSamples - 1));
  EXPECT_EQ(f[last + ".header.stamp.nanosec"], std::to_string(1000 * (kWrenchSamples - 1)));
  EXPECT_EQ(f[last + ".header.frame_id"], "ft_sensor");
  EXPECT_NEAR(std::stod(f[last + ".wrench.force.x"]), 0.5 * (kWrenchSamples - 1), 1e-12);
  EXPECT_NEAR(std::stod(f[last + ".wrench.force.y"]), -1.0 * (kWrenchSamples - 1), 1e-12);
  EXPECT_NEAR(std::stod(f[last + ".wrench.torque.z"]), 1e-3 * (kWrenchSamples - 1), 1e-15);
  EXPECT_EQ(f[std::string("last.") + kJoints + ".name[2]"], "hexa_z");
  EXPECT_NEAR(std::stod(f[std::string("last.") + kJoints + ".position[2]"]), -0.6, 1e-12);
  EXPECT_EQ(f[std::string("first.") + kState + ".state"], "running");
  EXPECT_EQ(f[std::string("first.") + kState + ".header.stamp.sec"], "42");

  // CSV: one file per topic, a row per message, decoded from the same bytes.
  const auto csv = read_lines((dir_ / "csv" / "moth_test_wrench.csv").string());
  ASSERT_EQ(csv.size(), static_cast<std::size_t>(kWrenchSamples + 1));
  EXPECT_EQ(csv[0],
            "log_time_ns,publish_time_ns,header.stamp.sec,header.stamp.nanosec,header.frame_id,"
            "wrench.force.x,wrench.force.y,wrench.force.z,wrench.torque.x,wrench.torque.y,"
            "wrench.torque.z");
  EXPECT_THAT(csv.back(),
              HasSubstr(",299,199000,ft_sensor,99.5,-199,0.25,0,0,0.19900000000000001"));
  const auto joints_csv = read_lines((dir_ / "csv" / "moth_test_joints.csv").string());
  ASSERT_EQ(joints_csv.size(), 4u);
  EXPECT_THAT(joints_csv[0],
              HasSubstr("name[0],name[1],name[2],position[0],position[1],position[2]"));
}

TEST_F(MothRecord, DurationStopsTheRecordingAndTheDdsConfigFileIsUsed) {
  moth_msgs_msg_dds__ExecutiveState_ state{};
  state.header.frame_id = const_cast<char*>("");
  state.state = const_cast<char*>("armed");
  state.fault = const_cast<char*>("");
  ASSERT_EQ(dds_write(state_, &state), DDS_RETCODE_OK);
  // The configuration comes from --dds-config, over the environment the child inherits, which
  // here names a file that does not exist (Cyclone would refuse to start with it).
  const std::string config = (dir_ / "loopback.xml").string();
  std::ofstream(config) << moth::test::kLoopbackConfig;
  setenv("CYCLONEDDS_URI", "file:///nonexistent/moth-no-such-config.xml", 1);
  const pid_t recorder = start_recorder({"--duration", "2", "--dds-config", config});
  ASSERT_GT(recorder, 0);
  // Ends by itself (the bound is only there to fail instead of hanging).
  ASSERT_EQ(moth::test::wait_exit(recorder, 60.0), 0) << recorder_output();
  auto f = read_back(mcap());
  EXPECT_EQ(f["stream.done"], "true");
  EXPECT_EQ(f[std::string("first.") + kState + ".state"], "armed");
  EXPECT_EQ(f[std::string("count.") + kState], "1");
}

}  // namespace
