// moth as a separate process, this test the other end, both with the shipped
// config/dds/loopback.xml through the plain Cyclone DDS C API (what any stock Cyclone peer on
// the machine would use):
//   - a `moth run` child publishes; this process receives its topics and compares every
//     WrenchStamped with the run's log.csv row of the same stamp; discovery shows the ROS type
//     names and QoS; `moth mon --once` (another child) lists the topics;
//   - a wrong or unreadable DDS configuration stops `moth run` at start-up with status 2;
//   - this process is the operator of a hils2-like `moth run` (operator: {source: dds}) and
//     sends the scripted profile's forces: the metrics match the scripted run's.
#include <dds/dds.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "dds_test_util.h"
#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/catalog/catalog.h"
#include "hil/dds/qos.h"
#include "hil/dds/stamp.h"
#include "hil/scenario/runner.h"
#include "moth_msgs/msg/ExecutiveState.h"

#if defined(__SANITIZE_THREAD__)
// libddsc is not built with TSan (see loopback_test.cc): its internal hand-offs are invisible.
extern "C" const char* __tsan_default_suppressions() { return "race:libddsc.so\n"; }
#endif

namespace moth::hil::dds {
namespace {

using test::Child;
using test::wait_until;

const std::string kMoth = MOTH_EXE;
const std::string kLoopback = test::kSource + "/config/dds/loopback.xml";

// This process's participant, configured from the shipped file as a stock peer would be.
class Peer {
 public:
  Peer() {
    domain_ = dds_create_domain(test::test_domain_id(), test::loopback_xml().c_str());
    participant_ = dds_create_participant(test::test_domain_id(), nullptr, nullptr);
  }
  ~Peer() {
    if (domain_ > 0) dds_delete(domain_);
  }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;
  [[nodiscard]] bool valid() const { return domain_ > 0 && participant_ > 0; }
  [[nodiscard]] dds_entity_t participant() const { return participant_; }

  dds_entity_t reader(const dds_topic_descriptor_t& type, const char* name, const dds_qos_t* qos) {
    return dds_create_reader(
        participant_, dds_create_topic(participant_, &type, name, nullptr, nullptr), qos, nullptr);
  }
  dds_entity_t writer(const dds_topic_descriptor_t& type, const char* name, const dds_qos_t* qos) {
    return dds_create_writer(
        participant_, dds_create_topic(participant_, &type, name, nullptr, nullptr), qos, nullptr);
  }

 private:
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
};

std::vector<std::string> moth_args(std::vector<std::string> args) {
  args.insert(args.begin(), kMoth);
  return args;
}

std::string domain_arg() { return std::to_string(test::test_domain_id()); }

// log.csv: cycle -> row, and the column index of each name.
struct Log {
  std::map<std::string, std::size_t> column;
  std::map<long long, std::vector<double>> by_cycle;
};
Log read_log(const std::string& path) {
  Log log;
  std::istringstream in(test::read_text(path));
  std::string line;
  std::getline(in, line);
  std::istringstream header(line);
  std::string name;
  for (std::size_t i = 0; std::getline(header, name, ','); ++i) log.column[name] = i;
  while (std::getline(in, line)) {
    std::vector<double> values;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) values.push_back(std::strtod(cell.c_str(), nullptr));
    log.by_cycle[static_cast<long long>(values.at(0))] = values;
  }
  return log;
}

struct Endpoint {
  std::string type;
  dds_reliability_kind_t reliability{};
  dds_durability_kind_t durability{};
  dds_history_kind_t history{};
  int32_t depth{};
  dds_data_representation_id_t representation = -1;
};

void take_publications(dds_entity_t reader, std::map<std::string, Endpoint>& seen) {
  void* samples[32] = {};
  dds_sample_info_t infos[32];
  dds_return_t n = 0;
  while ((n = dds_take(reader, samples, infos, 32, 32)) > 0) {
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto& e = *static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      Endpoint ep;
      ep.type = e.type_name;
      dds_duration_t blocking{};
      dds_qget_reliability(e.qos, &ep.reliability, &blocking);
      dds_qget_durability(e.qos, &ep.durability);
      dds_qget_history(e.qos, &ep.history, &ep.depth);
      uint32_t nrep = 0;
      dds_data_representation_id_t* reps = nullptr;
      if (dds_qget_data_representation(e.qos, &nrep, &reps)) {
        if (nrep == 1) ep.representation = reps[0];
        dds_free(reps);
      }
      seen[e.topic_name] = ep;
    }
    dds_return_loan(reader, samples, n);
  }
}

TEST(DdsProcess, SeparateSubscriberReceivesTheRunsTopicsWithTheLoggedValues) {
#if defined(__SANITIZE_THREAD__)
  // What this test checks depends on two processes keeping pace on the wall clock (the run's
  // best-effort samples reaching the subscriber, a real-time run losing no snapshot, moth mon's
  // one-shot window catching the rates); under ThreadSanitizer every process runs 5-15x slower
  // and that breaks down. The races TSan looks for on these paths are covered in-process by
  // hil_dds_operator_test and hil_dds_loopback_test.
  GTEST_SKIP() << "timing-dependent across processes; not meaningful under ThreadSanitizer";
#endif
  Peer peer;
  ASSERT_TRUE(peer.valid());
  const UniqueQos deep(state_stream_qos());
  dds_qset_history(deep.get(), DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t wrench =
      peer.reader(geometry_msgs_msg_dds__WrenchStamped__desc, "rt/moth/hil/wrench", deep.get());
  const UniqueQos latched(status_qos());
  const dds_entity_t state = peer.reader(moth_msgs_msg_dds__ExecutiveState__desc,
                                         "rt/moth/executive/state", latched.get());
  const dds_entity_t publications =
      dds_create_reader(peer.participant(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  ASSERT_GT(wrench, 0);
  ASSERT_GT(state, 0);
  ASSERT_GT(publications, 0);

  const std::string dir = test::temp_dir("separate-subscriber");
  const std::string scenario = test::hils2_variant(
      dir + "/hils2.yaml", "operator:\n  master_force_N: [[0.0, 0.0], [0.2, 3.0], [2.0, 3.0]]", 3.0,
      "delay_s: 5.0", "delay_s: 0.5");
  Child run(moth_args({"run", scenario, "--clock", "realtime", "--out", dir + "/run", "-q",
                       "--dds-config", kLoopback, "--dds-domain", domain_arg()}),
            dir + "/run.out", dir + "/run.err");
  ASSERT_TRUE(run.started());

  struct Got {
    double stamp_s;
    double w[6];
    std::string frame;
  };
  std::vector<Got> got;
  std::map<std::string, Endpoint> endpoints;
  std::string final_state;
  std::unique_ptr<Child> mon;
  auto take = [&] {
    void* samples[64] = {};
    dds_sample_info_t infos[64];
    dds_return_t n = 0;
    while ((n = dds_take(wrench, samples, infos, 64, 64)) > 0) {
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto& m = *static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[i]);
        got.push_back({stamp_seconds(m.header.stamp),
                       {m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x,
                        m.wrench.torque.y, m.wrench.torque.z},
                       m.header.frame_id});
      }
      dds_return_loan(wrench, samples, n);
    }
    while ((n = dds_take(state, samples, infos, 64, 64)) > 0) {
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          final_state = static_cast<const moth_msgs_msg_dds__ExecutiveState_*>(samples[i])->state;
        }
      }
      dds_return_loan(state, samples, n);
    }
    take_publications(publications, endpoints);
    // Once moth's topics are up, list them with `moth mon --once` from a third process.
    if (!mon && endpoints.count("rt/moth/hil/wrench") != 0) {
      mon = std::make_unique<Child>(moth_args({"mon", "--once", "--duration", "1.0", "--dds-config",
                                               kLoopback, "--dds-domain", domain_arg()}),
                                    dir + "/mon.out", dir + "/mon.err");
    }
  };
  const bool finished = wait_until(
      [&] {
        take();
        return !run.running();
      },
      120.0);
  ASSERT_TRUE(finished) << "moth run did not finish";
  wait_until(
      [&] {
        take();
        return final_state == "stopped";
      },
      5.0);
  ASSERT_EQ(run.wait(1.0), 0) << run.out() << run.err();
  EXPECT_THAT(run.out(), ::testing::HasSubstr(" 0 snapshots lost"));
  EXPECT_EQ(final_state, "stopped");

  // Values: every received sample equals the log.csv row of its stamp (log.csv prints 9
  // significant digits, so the tolerance is 1e-8 relative).
  const Log log = read_log(dir + "/run/log.csv");
  const char* kColumns[6] = {"f_s_x_N",   "f_s_y_N",   "f_s_z_N",
                             "f_s_tx_Nm", "f_s_ty_Nm", "f_s_tz_Nm"};
  std::size_t matched = 0;
  double max_force = 0;
  for (const Got& g : got) {
    const long long cycle = std::llround(g.stamp_s / 0.001);
    ASSERT_NEAR(g.stamp_s, cycle * 0.001, 1e-9);
    const auto row = log.by_cycle.find(cycle);
    ASSERT_NE(row, log.by_cycle.end()) << "no log row for stamp " << g.stamp_s;
    for (int k = 0; k < 6; ++k) {
      const double logged = row->second.at(log.column.at(kColumns[k]));
      EXPECT_NEAR(g.w[k], logged, 1e-8 * std::max(1.0, std::abs(logged)))
          << kColumns[k] << " at cycle " << cycle;
    }
    EXPECT_EQ(g.frame, "world");
    max_force = std::max(max_force, std::abs(g.w[0]));
    ++matched;
  }
  const std::size_t rows = log.by_cycle.size();
  std::printf("received %zu of %zu WrenchStamped samples (%.2f %%), max |f_s,x| %.3f N\n", matched,
              rows, 100.0 * static_cast<double>(matched) / static_cast<double>(rows), max_force);
  // Best effort over loopback: a sample may be dropped on a loaded machine, most arrive.
  EXPECT_GT(matched, rows / 2);
  EXPECT_GT(max_force, 0.1);  // the operator's push reached the slave: not a run of zeros

  // Discovery: ROS 2 type names and the two QoS profiles.
  auto expect_endpoint = [&](const std::string& topic, const std::string& type, bool latched_qos) {
    SCOPED_TRACE(topic);
    ASSERT_EQ(endpoints.count(topic), 1u);
    const Endpoint& e = endpoints.at(topic);
    EXPECT_EQ(e.type, type);
    EXPECT_EQ(e.reliability, latched_qos ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT);
    EXPECT_EQ(e.durability, latched_qos ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    EXPECT_EQ(e.history, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(e.depth, 1);
    EXPECT_EQ(e.representation, DDS_DATA_REPRESENTATION_XCDR1);
  };
  expect_endpoint("rt/moth/hil/wrench", "geometry_msgs::msg::dds_::WrenchStamped_", false);
  expect_endpoint("rt/moth/virtual/wrench", "geometry_msgs::msg::dds_::WrenchStamped_", false);
  expect_endpoint("rt/moth/payload/pose", "geometry_msgs::msg::dds_::PoseStamped_", false);
  expect_endpoint("rt/moth/slave/twist", "geometry_msgs::msg::dds_::TwistStamped_", false);
  expect_endpoint("rt/moth/table/joint_states", "sensor_msgs::msg::dds_::JointState_", false);
  expect_endpoint("rt/moth/executive/cycle_stats", "moth_msgs::msg::dds_::CycleStats_", false);
  expect_endpoint("rt/moth/executive/state", "moth_msgs::msg::dds_::ExecutiveState_", true);
  expect_endpoint("rt/moth/diagnostics", "diagnostic_msgs::msg::dds_::DiagnosticArray_", true);
  EXPECT_EQ(endpoints.count("rt/moth/demo/state"), 0u);  // its signals are not in hils2

  // moth mon --once: TOPIC TAB TYPE TAB RATE_HZ TAB WRITERS TAB SAMPLES.
  ASSERT_TRUE(mon);
  ASSERT_EQ(mon->wait(30.0), 0) << mon->err();
  const std::string listing = mon->out();
  std::smatch m;
  const std::regex wrench_line(
      R"((^|\n)/moth/hil/wrench\tgeometry_msgs/msg/WrenchStamped\t([0-9.]+)\t1\t([0-9]+)\n)");
  ASSERT_TRUE(std::regex_search(listing, m, wrench_line)) << listing;
  EXPECT_GT(std::stod(m[2]), 0.0);
  EXPECT_GT(std::stoll(m[3]), 0);
  EXPECT_THAT(listing,
              ::testing::HasSubstr("/moth/executive/state\tmoth_msgs/msg/ExecutiveState\t"));
  EXPECT_THAT(listing,
              ::testing::HasSubstr("/moth/diagnostics\tdiagnostic_msgs/msg/DiagnosticArray\t"));
}

TEST(DdsProcess, WrongOrUnreadableConfigIsAStartUpError) {
  const std::string dir = test::temp_dir("bad-config");
  const std::string demo = test::kSource + "/config/scenarios/demo.yaml";
  {
    Child run(moth_args({"run", demo, "--out", dir + "/a", "--dds-config", dir + "/missing.xml"}),
              dir + "/a.out", dir + "/a.err");
    EXPECT_EQ(run.wait(60.0), 2);
    EXPECT_THAT(run.err(), ::testing::HasSubstr("dds config (--dds-config): " + dir +
                                                "/missing.xml: cannot read the file"));
  }
  {
    const std::string bad =
        test::write_file(dir + "/bad.xml",
                         "<CycloneDDS><Domain><General><NoSuchSetting/></General></Domain>"
                         "</CycloneDDS>");
    Child run(moth_args({"run", demo, "--out", dir + "/b", "--dds-config", bad}), dir + "/b.out",
              dir + "/b.err");
    EXPECT_EQ(run.wait(60.0), 2);
    EXPECT_THAT(run.err(), ::testing::HasSubstr("Cyclone DDS rejected it"));
  }
  {
    setenv("MOTH_DDS_CONFIG", (dir + "/also-missing.xml").c_str(), 1);
    Child run(moth_args({"run", demo, "--out", dir + "/c"}), dir + "/c.out", dir + "/c.err");
    unsetenv("MOTH_DDS_CONFIG");
    EXPECT_EQ(run.wait(60.0), 2);
    EXPECT_THAT(run.err(), ::testing::HasSubstr("dds config (MOTH_DDS_CONFIG): "));
  }
  {
    // --no-dds: no DDS at all, so the bad variable does not matter.
    setenv("MOTH_DDS_CONFIG", (dir + "/also-missing.xml").c_str(), 1);
    Child run(moth_args({"run", demo, "--out", dir + "/d", "--no-dds", "--duration", "0.1", "-q"}),
              dir + "/d.out", dir + "/d.err");
    unsetenv("MOTH_DDS_CONFIG");
    EXPECT_EQ(run.wait(60.0), 0) << run.err();
    EXPECT_THAT(run.out(), ::testing::Not(::testing::HasSubstr("dds ")));
  }
}

// The scripted profile of hils2 compressed four times in time (a quick push at 0.5 s, the hold,
// the release at 4.75 s), with a 1 s delay each way and 7 s of run: hils2's shape in a quarter
// of the time.
constexpr double kProfile[][2] = {{0.0, 0.0}, {0.5, 0.0},  {0.6, 3.0}, {1.0, 2.7}, {1.75, 2.3},
                                  {2.5, 2.8}, {3.25, 2.1}, {4.0, 2.5}, {4.5, 2.4}, {4.75, 0.0}};

double profile_at(double t) {
  const std::size_t n = std::size(kProfile);
  if (t <= kProfile[0][0]) return kProfile[0][1];
  for (std::size_t i = 1; i < n; ++i) {
    if (t <= kProfile[i][0]) {
      const double a = (t - kProfile[i - 1][0]) / (kProfile[i][0] - kProfile[i - 1][0]);
      return kProfile[i - 1][1] + a * (kProfile[i][1] - kProfile[i - 1][1]);
    }
  }
  return kProfile[n - 1][1];
}

std::map<std::string, double> summary_metrics(const std::string& json) {
  std::map<std::string, double> out;
  const auto at = json.find("\"metrics\"");
  if (at == std::string::npos) return out;
  const std::string block = json.substr(at, json.find('}', at) - at);
  const std::regex entry(R"re("([A-Za-z_0-9]+)": (-?[0-9.eE+-]+|null))re");
  for (auto it = std::sregex_iterator(block.begin(), block.end(), entry);
       it != std::sregex_iterator(); ++it) {
    out[(*it)[1]] = (*it)[2] == "null" ? std::nan("") : std::stod((*it)[2]);
  }
  return out;
}

// A separate process (this test) is the operator of a real-time `moth run`: it follows the
// run's cycle time on /moth/hil/wrench (1 kHz, header.stamp = the cycle time) and sends the
// scripted profile's force for the next cycle on /moth/operator/wrench. The metrics must match
// the scripted stepped run within 2 % each: the profile's steepest slope is 30 N/s, so a sample
// a cycle late changes f_m by 0.03 N for a few cycles (measured: 0.3 % at most, on a machine
// loaded enough for 275 overruns in the 7 s).
TEST(DdsProcess, Hils2LikeRunDrivenOverDdsMatchesTheScriptedRun) {
#if defined(__SANITIZE_THREAD__)
  // What this test checks depends on two processes keeping pace on the wall clock (the run's
  // best-effort samples reaching the subscriber, a real-time run losing no snapshot, moth mon's
  // one-shot window catching the rates); under ThreadSanitizer every process runs 5-15x slower
  // and that breaks down. The races TSan looks for on these paths are covered in-process by
  // hil_dds_operator_test and hil_dds_loopback_test.
  GTEST_SKIP() << "timing-dependent across processes; not meaningful under ThreadSanitizer";
#endif
  const std::string dir = test::temp_dir("hils2-over-dds");
  std::string script = "operator:\n  master_force_N:\n";
  for (const auto& p : kProfile) {
    script += "    - [" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + "]\n";
  }
  const std::string scripted =
      test::hils2_variant(dir + "/scripted.yaml", script, 7.0, "delay_s: 5.0", "delay_s: 1.0");
  std::string over_dds = test::hils2_variant(dir + "/over-dds.yaml", "operator: {source: dds}", 7.0,
                                             "delay_s: 5.0", "delay_s: 1.0");
  // Real time on a shared machine: a late cycle must still run (policy late), or the skipped
  // slots would step the plant fewer times than the scripted run does.
  std::string text = test::read_text(over_dds);
  test::replace_all(text, "  clock: stepped\n", "  clock: stepped\n  overrun_policy: late\n");
  test::write_file(over_dds, text);
  Scenario reference_scenario = load_scenario(scripted);
  RunOptions reference_options;
  reference_options.clock = rt::ClockKind::kStepped;
  const RunOutcome reference = run_scenario(reference_scenario, reference_options);
  ASSERT_EQ(reference.result.state, rt::State::kStopped);

  Peer peer;
  ASSERT_TRUE(peer.valid());
  const UniqueQos state_qos(state_stream_qos());
  const dds_entity_t clock_reader = peer.reader(geometry_msgs_msg_dds__WrenchStamped__desc,
                                                "rt/moth/hil/wrench", state_qos.get());
  const dds_entity_t op_writer = peer.writer(geometry_msgs_msg_dds__WrenchStamped__desc,
                                             "rt/moth/operator/wrench", state_qos.get());
  ASSERT_GT(clock_reader, 0);
  ASSERT_GT(op_writer, 0);
  const dds_entity_t waitset = dds_create_waitset(peer.participant());
  const dds_entity_t data = dds_create_readcondition(clock_reader, DDS_ANY_STATE);
  ASSERT_EQ(dds_waitset_attach(waitset, data, 0), DDS_RETCODE_OK);

  Child run(moth_args({"run", over_dds, "--clock", "realtime", "--out", dir + "/run", "-q",
                       "--dds-config", kLoopback, "--dds-domain", domain_arg()}),
            dir + "/run.out", dir + "/run.err");
  ASSERT_TRUE(run.started());
  std::uint64_t sent = 0;
  double last_stamp = -1;
  static char frame[] = "operator";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (run.running() && std::chrono::steady_clock::now() < deadline) {
    (void)dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(20));
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const dds_return_t n = dds_take(clock_reader, samples, infos, 16, 16);
    double newest = -1;
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        newest = std::max(
            newest,
            stamp_seconds(static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[i])
                              ->header.stamp));
      }
    }
    if (n > 0) dds_return_loan(clock_reader, samples, n);
    if (newest <= last_stamp) continue;
    last_stamp = newest;
    // The row of cycle k arrives while the cycle k + 1 is due: its force is the profile's there.
    geometry_msgs_msg_dds__WrenchStamped_ m{};
    set_stamp(m.header, newest + 0.001, frame);
    m.wrench.force = {profile_at(newest + 0.001), 0.0, 0.0};
    if (dds_write(op_writer, &m) == DDS_RETCODE_OK) ++sent;
  }
  ASSERT_EQ(run.wait(10.0), 0) << run.out() << run.err();
  std::printf("%s", run.out().c_str());
  const auto got = summary_metrics(test::read_text(dir + "/run/summary.json"));
  ASSERT_FALSE(got.empty());
  // At most one per cycle (late cycles run back to back, and then only the newest is answered).
  EXPECT_GT(sent, 1000u);
  std::size_t compared = 0;
  for (const auto& [key, value] : reference.metrics.entries()) {
    if (std::isnan(value)) continue;
    ASSERT_EQ(got.count(key), 1u) << key;
    const double tolerance = 0.02 * std::abs(value) + 1e-12;
    std::printf("  %-28s scripted %12.6g  over DDS %12.6g  (tolerance %.3g)\n", key.c_str(), value,
                got.at(key), tolerance);
    EXPECT_NEAR(got.at(key), value, tolerance) << key;
    ++compared;
  }
  EXPECT_GE(compared, 4u);
}

}  // namespace
}  // namespace moth::hil::dds
