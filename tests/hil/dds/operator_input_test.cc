// Operator input over DDS, in one process: the executive runs hils2 with operator: {source: dds}
// and moth's DDS session (publisher + operator subscriber); the test's operator writes
// /moth/operator/wrench from a participant of its own, and reads what moth publishes back.
#include <dds/dds.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "dds_test_util.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/catalog/catalog.h"
#include "hil/dds/qos.h"
#include "hil/dds/run_session.h"
#include "hil/scenario/runner.h"
#include "moth_msgs/msg/OperatorInputStatus.h"

#if defined(__SANITIZE_THREAD__)
// libddsc is not built with TSan (see loopback_test.cc): its internal hand-offs are invisible.
extern "C" const char* __tsan_default_suppressions() { return "race:libddsc.so\n"; }
#endif

namespace moth::hil::dds {
namespace {

using test::wait_until;

// The test's side of the domain: the operator's writer and readers of what moth publishes.
class OperatorPeer {
 public:
  explicit OperatorPeer(dds_domainid_t domain) {
    participant_ = dds_create_participant(domain, nullptr, nullptr);
    const UniqueQos state(state_stream_qos());
    wrench_writer_ = dds_create_writer(
        participant_,
        dds_create_topic(participant_, &geometry_msgs_msg_dds__WrenchStamped__desc,
                         "rt/moth/operator/wrench", nullptr, nullptr),
        state.get(), nullptr);
    const UniqueQos deep(state_stream_qos());
    dds_qset_history(deep.get(), DDS_HISTORY_KEEP_LAST, 4096);
    master_reader_ = dds_create_reader(
        participant_,
        dds_create_topic(participant_, &geometry_msgs_msg_dds__WrenchStamped__desc,
                         "rt/moth/operator/master_force", nullptr, nullptr),
        deep.get(), nullptr);
    const UniqueQos latched(status_qos());
    status_reader_ = dds_create_reader(
        participant_,
        dds_create_topic(participant_, &moth_msgs_msg_dds__OperatorInputStatus__desc,
                         "rt/moth/operator/status", nullptr, nullptr),
        latched.get(), nullptr);
  }
  ~OperatorPeer() { dds_delete(participant_); }
  OperatorPeer(const OperatorPeer&) = delete;
  OperatorPeer& operator=(const OperatorPeer&) = delete;

  [[nodiscard]] bool valid() const {
    return participant_ > 0 && wrench_writer_ > 0 && master_reader_ > 0 && status_reader_ > 0;
  }
  bool matched() const {
    return wait_until([&] {
      dds_publication_matched_status_t s{};
      return dds_get_publication_matched_status(wrench_writer_, &s) == DDS_RETCODE_OK &&
             s.current_count >= 1;
    });
  }
  void send(double fx, double fy, double fz, double tx = 0, double ty = 0, double tz = 0) const {
    geometry_msgs_msg_dds__WrenchStamped_ m{};
    static char frame[] = "operator";
    m.header.frame_id = frame;
    m.wrench.force = {fx, fy, fz};
    m.wrench.torque = {tx, ty, tz};
    (void)dds_write(wrench_writer_, &m);
  }
  // f_m.x of every /moth/operator/master_force sample taken so far, in order.
  const std::vector<double>& master_force_x() {
    void* samples[64] = {};
    dds_sample_info_t infos[64];
    dds_return_t n = 0;
    while ((n = dds_take(master_reader_, samples, infos, 64, 64)) > 0) {
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          master_x_.push_back(static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[i])
                                  ->wrench.force.x);
        }
      }
      dds_return_loan(master_reader_, samples, n);
    }
    return master_x_;
  }
  // The newest /moth/operator/status sample, if one came.
  bool latest_status(moth_msgs_msg_dds__OperatorInputStatus_& out, std::string& last) {
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_take(status_reader_, samples, infos, 8, 8);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      out = *static_cast<const moth_msgs_msg_dds__OperatorInputStatus_*>(samples[i]);
      last = out.last_rejection;
      out.last_rejection = nullptr;
      have_status_ = true;
    }
    if (n > 0) dds_return_loan(status_reader_, samples, n);
    return have_status_;
  }
  [[nodiscard]] dds_entity_t writer() const noexcept { return wrench_writer_; }

 private:
  dds_entity_t participant_ = 0;
  dds_entity_t wrench_writer_ = 0;
  dds_entity_t master_reader_ = 0;
  dds_entity_t status_reader_ = 0;
  std::vector<double> master_x_;
  bool have_status_ = false;
};

DdsRunOptions session_options(const std::string& topics_file) {
  DdsRunOptions o;
  o.config = test::kSource + "/config/dds/loopback.xml";
  o.domain_id = test::test_domain_id();
  o.topics_file = topics_file;
  return o;
}

// Bounds, NaN, the unarmed case and stale input, each counted, published and logged.
TEST(DdsOperatorInput, RejectsBadAndUnarmedInputAndZeroesStaleInput) {
  const std::string dir = test::temp_dir("operator-validation");
  const std::string scenario_path =
      test::hils2_variant(dir + "/hils2-dds.yaml", "operator: {source: dds}", 600);
  // Only the topic the test reads back, and a short stale timeout.
  const std::string topics = test::write_file(
      dir + "/topics.yaml",
      "topics:\n"
      "  - {name: /moth/operator/master_force, type: geometry_msgs/WrenchStamped,\n"
      "     force: {x: f_m_x_N, y: f_m_y_N, z: f_m_z_N}}\n"
      "operator: {max_force_N: 100, max_torque_Nm: 20, stale_timeout_s: 0.2}\n");
  Scenario scenario = load_scenario(scenario_path);
  DdsRunSession session(session_options(topics));
  OperatorPeer peer(test::test_domain_id());
  ASSERT_TRUE(peer.valid());

  ::testing::internal::CaptureStderr();
  std::atomic<bool> stop{false};
  std::atomic<rt::Executive*> executive{nullptr};
  RunOptions options;
  options.stop_flag = &stop;
  OperatorInputCounts before_arming{};
  options.before_run = [&](rt::Executive& e) {
    session.attach(e);
    // Configured, not armed yet: a valid sample is refused.
    ASSERT_TRUE(peer.matched());
    peer.send(1.0, 0, 0);
    ASSERT_TRUE(wait_until([&] { return session.operator_input()->counts().received == 1; }));
    before_arming = session.operator_input()->counts();
    executive.store(&e);
  };
  options.after_run = [&] { session.detach(); };
  RunOutcome outcome;
  std::thread runner([&] { outcome = run_scenario(scenario, options); });
  const OperatorInputSubscriber* op = nullptr;

  auto finish = [&] {
    stop.store(true);
    runner.join();
  };
  if (!wait_until([&] { return executive.load() != nullptr; })) {
    finish();
    FAIL() << "before_run never completed";
  }
  op = session.operator_input();
  EXPECT_EQ(before_arming.rejected_not_armed, 1u);
  EXPECT_EQ(before_arming.accepted, 0u);
  ASSERT_TRUE(wait_until([&] { return executive.load()->state() == rt::State::kRunning; }));

  auto received = [&](std::uint64_t n) {
    return wait_until([&] { return op->counts().received == n; });
  };
  peer.send(std::nan(""), 0, 0);
  EXPECT_TRUE(received(2));
  peer.send(90, 0, 60);  // |f| = 108 N > 100 N
  EXPECT_TRUE(received(3));
  peer.send(0, 0, 0, 0, 30, 0);  // |t| = 30 Nm > 20 Nm
  EXPECT_TRUE(received(4));
  peer.send(0, std::numeric_limits<double>::infinity(), 0);
  EXPECT_TRUE(received(5));
  // Nothing accepted so far: the cycle has only ever seen zero force.
  EXPECT_EQ(op->counts().accepted, 0u);
  peer.send(2.5, 0, 0);
  EXPECT_TRUE(received(6));
  // The cycle takes it: f_m.x = 2.5 appears on the published master force ...
  EXPECT_TRUE(wait_until([&] {
    const auto& x = peer.master_force_x();
    return !x.empty() && x.back() == 2.5;
  }));
  // ... and, with nothing more sent, goes stale: f_m back to exactly 0.
  EXPECT_TRUE(wait_until([&] { return op->counts().stale; }));
  EXPECT_TRUE(wait_until([&] {
    const auto& x = peer.master_force_x();
    return !x.empty() && x.back() == 0.0;
  }));
  const OperatorInputCounts c = op->counts();
  EXPECT_EQ(c.received, 6u);
  EXPECT_EQ(c.accepted, 1u);
  EXPECT_EQ(c.rejected_not_finite, 2u);
  EXPECT_EQ(c.rejected_out_of_bounds, 2u);
  EXPECT_EQ(c.rejected_not_armed, 1u);
  EXPECT_EQ(c.stale_timeouts, 1u);
  // Every value the cycle used was 0 or the accepted 2.5 (none of the rejected ones).
  for (double x : peer.master_force_x()) EXPECT_TRUE(x == 0.0 || x == 2.5) << x;

  // Published: the status topic reaches the same counts.
  moth_msgs_msg_dds__OperatorInputStatus_ status{};
  std::string last;
  EXPECT_TRUE(wait_until([&] {
    return peer.latest_status(status, last) && status.received == 6 && status.stale_timeouts == 1;
  }));
  EXPECT_EQ(status.accepted, 1u);
  EXPECT_EQ(status.rejected_not_finite, 2u);
  EXPECT_EQ(status.rejected_out_of_bounds, 2u);
  EXPECT_EQ(status.rejected_not_armed, 1u);
  EXPECT_TRUE(status.stale);
  EXPECT_EQ(last, "not finite: force.y is inf");

  finish();
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(outcome.result.state, rt::State::kStopped);
  EXPECT_EQ(outcome.result.rows_lost, 0u);
  EXPECT_EQ(outcome.result.rt_allocations, 0u);
  // Logged, one line per rejection (the first five), and the stale event.
  EXPECT_THAT(log, ::testing::HasSubstr("operator sample rejected (not armed: the executive is "
                                        "configured)"));
  EXPECT_THAT(log, ::testing::HasSubstr("operator sample rejected (not finite: force.x is nan)"));
  EXPECT_THAT(log, ::testing::HasSubstr(
                       "operator sample rejected (out of bounds: |force| = 108.167 N > 100 N)"));
  EXPECT_THAT(log, ::testing::HasSubstr(
                       "operator sample rejected (out of bounds: |torque| = 30 Nm > 20 Nm)"));
  EXPECT_THAT(log, ::testing::HasSubstr("operator input stale"));
}

// A flood of operator samples (100 per millisecond, zero force, every tenth one NaN) during a
// stepped run changes nothing the cycle computes: the same rows and metrics as the same run with
// no operator at all (f_m = 0 both ways), no lost row, no allocation on the cycle.
TEST(DdsOperatorInput, FloodOfSamplesDoesNotDisturbTheCycle) {
  const std::string dir = test::temp_dir("operator-flood");
  const std::string scenario_path =
      test::hils2_variant(dir + "/hils2-dds.yaml", "operator: {source: dds}", 8.0);

  auto run = [&](bool flood, OperatorInputCounts& counts, double& achieved_hz) {
    Scenario scenario = load_scenario(scenario_path);
    DdsRunSession session(session_options(""));  // the shipped table: everything published
    OperatorPeer peer(test::test_domain_id());
    EXPECT_TRUE(peer.valid());
    std::atomic<bool> running{false};
    std::atomic<bool> done{false};
    std::thread flooder;
    std::uint64_t sent = 0;
    double flood_s = 0;
    RunOptions options;
    options.clock = rt::ClockKind::kStepped;
    options.keep_rows = true;
    options.before_run = [&](rt::Executive& e) {
      session.attach(e);
      if (!flood) return;
      EXPECT_TRUE(peer.matched());
      flooder = std::thread([&] {
        const auto start = std::chrono::steady_clock::now();
        auto next = start;
        while (!done.load()) {
          for (int i = 0; i < 100; ++i, ++sent) {
            peer.send(sent % 10 == 9 ? std::nan("") : 0.0, 0, 0);
          }
          next += std::chrono::milliseconds(1);
          std::this_thread::sleep_until(next);
        }
        flood_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      });
      (void)running;
    };
    options.after_run = [&] {
      done.store(true);
      if (flooder.joinable()) flooder.join();
      session.detach();
      counts = session.operator_input()->counts();
    };
    RunOutcome outcome = run_scenario(scenario, options);
    achieved_hz = flood_s > 0 ? static_cast<double>(sent) / flood_s : 0.0;
    return outcome;
  };

  OperatorInputCounts quiet{}, flooded{};
  double unused = 0, achieved_hz = 0;
  const RunOutcome a = run(false, quiet, unused);
  const RunOutcome b = run(true, flooded, achieved_hz);
  std::printf(
      "flood: %.0f samples/s sent; moth took %llu (%llu accepted, %llu NaN rejected, "
      "%llu before arming)\n",
      achieved_hz, static_cast<unsigned long long>(flooded.received),
      static_cast<unsigned long long>(flooded.accepted),
      static_cast<unsigned long long>(flooded.rejected_not_finite),
      static_cast<unsigned long long>(flooded.rejected_not_armed));
  EXPECT_EQ(quiet.received, 0u);
  // The flood reached the subscriber and was judged.
  EXPECT_GT(flooded.accepted, 1000u);
  EXPECT_GT(flooded.rejected_not_finite, 100u);

  for (const RunOutcome* r : {&a, &b}) {
    EXPECT_EQ(r->result.state, rt::State::kStopped);
    EXPECT_EQ(r->result.rows_lost, 0u);
    EXPECT_EQ(r->result.rt_allocations, 0u);
  }
  ASSERT_EQ(a.rows.size(), b.rows.size());
  ASSERT_EQ(a.metrics.entries().size(), b.metrics.entries().size());
  for (std::size_t i = 0; i < a.metrics.entries().size(); ++i) {
    EXPECT_EQ(a.metrics.entries()[i], b.metrics.entries()[i]);  // bit for bit
  }
  // Every logged value but the input's own sequence number and age, row by row, bit for bit.
  std::size_t compared = 0;
  for (std::size_t c = 0; c < a.signal_names.size(); ++c) {
    const std::string& name = a.signal_names[c];
    if (name == "operator_input_seq" || name == "operator_input_age_s") continue;
    for (std::size_t r = 0; r < a.rows.size(); ++r) {
      if (a.rows[r].values[c] != b.rows[r].values[c]) {
        ADD_FAILURE() << name << " differs at row " << r << ": " << a.rows[r].values[c] << " vs "
                      << b.rows[r].values[c];
        break;
      }
    }
    ++compared;
  }
  EXPECT_GT(compared, 50u);
}

}  // namespace
}  // namespace moth::hil::dds
