#pragma once
// The operator's master force f_m over DDS: a reader of /moth/operator/wrench
// (geometry_msgs/WrenchStamped) on a thread of its own, feeding the executive's input slot
// "operator" (a latest-value buffer the earth task reads each cycle; hil/space/teleop_tasks.h).
//
// Every sample taken from the topic is judged (judge_operator_wrench) before it may reach the
// cycle:
//   - every component finite, else rejected (not finite);
//   - |force| <= max_force_N and |torque| <= max_torque_Nm, else rejected (out of bounds);
//   - the executive armed or running, else rejected (not armed);
// and the newest accepted sample of each batch is written to the slot. Staleness: when no
// sample was accepted for stale_timeout_s (measured on this host's monotonic clock from the
// arrival), zero force is written to the slot once and the input counts as stale until the
// next accepted sample. Every rejection is counted, logged on stderr (the first few one by one,
// then a summary at most once a second: a flood of bad samples must not become a flood of
// lines) and published on /moth/operator/status (moth_msgs/OperatorInputStatus, RELIABLE,
// TRANSIENT_LOCAL) whenever a count changes, at most 10 times a second.
#include <dds/dds.h>

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>

#include "hil/dds/publication_config.h"
#include "hil/space/teleop_tasks.h"
#include "rt/core/executive.h"

namespace moth::hil::dds {

enum class OperatorVerdict : std::uint8_t { kAccepted, kNotFinite, kOutOfBounds, kNotArmed };
const char* to_string(OperatorVerdict verdict) noexcept;

// wrench: force xyz [N] then torque xyz [Nm]. `why` (may be null) gets the reason of a
// rejection, e.g. "force.x is nan" or "|force| = 150 N > 100 N".
OperatorVerdict judge_operator_wrench(const double (&wrench)[6], rt::State state,
                                      const OperatorInputConfig& limits, std::string* why);

struct OperatorInputCounts {
  std::uint64_t received{};
  std::uint64_t accepted{};
  std::uint64_t rejected_not_finite{};
  std::uint64_t rejected_out_of_bounds{};
  std::uint64_t rejected_not_armed{};
  std::uint64_t stale_timeouts{};
  bool stale{};
  [[nodiscard]] std::uint64_t rejected() const noexcept {
    return rejected_not_finite + rejected_out_of_bounds + rejected_not_armed;
  }
};

class OperatorInputSubscriber {
 public:
  // Non-RT, after executive.configure(): takes the writer of the slot "operator" (throws
  // std::invalid_argument when the scenario has none, std::logic_error when it is taken) and
  // creates the reader and the status writer (std::runtime_error when DDS refuses).
  OperatorInputSubscriber(dds_entity_t participant, const OperatorInputConfig& config,
                          rt::Executive& executive);
  ~OperatorInputSubscriber();  // stops the thread if still running
  OperatorInputSubscriber(const OperatorInputSubscriber&) = delete;
  OperatorInputSubscriber& operator=(const OperatorInputSubscriber&) = delete;

  void start();
  // After run() has returned (the slot belongs to the executive): stops and joins the thread,
  // publishes the final status and releases the slot's writer.
  void stop();

  // Any thread: the counts so far.
  [[nodiscard]] OperatorInputCounts counts() const noexcept;
  [[nodiscard]] const OperatorInputConfig& config() const noexcept { return config_; }

 private:
  void thread_main();
  void take_samples(std::int64_t now_ns);
  void reject(OperatorVerdict verdict, const std::string& why, std::int64_t now_ns);
  void publish_status();

  OperatorInputConfig config_;
  rt::Executive& executive_;
  std::optional<rt::InputWriter<OperatorInput>> slot_;
  dds_entity_t reader_ = 0;
  dds_entity_t status_writer_ = 0;
  dds_entity_t waitset_ = 0;
  dds_entity_t read_condition_ = 0;
  std::atomic<bool> stop_{false};
  bool stopped_ = false;  // stop() done: the executive may be gone
  std::thread thread_;
  // Counts: written by the subscriber thread only, read by any (relaxed: they are statistics).
  std::atomic<std::uint64_t> received_{0}, accepted_{0}, not_finite_{0}, out_of_bounds_{0},
      not_armed_{0}, stale_timeouts_{0};
  std::atomic<bool> stale_{false};
  // Subscriber thread only.
  std::int64_t last_accepted_ns_ = 0;
  bool any_accepted_ = false;
  bool zero_written_ = true;  // the slot holds zero force (nothing written counts as zero)
  std::string last_rejection_;
  std::uint64_t logged_ = 0;    // rejections logged one by one
  std::uint64_t unlogged_ = 0;  // rejections since the last summary line
  std::int64_t last_summary_ns_ = 0;
  std::int64_t last_status_ns_ = 0;
  double last_time_s_ = 0.0;          // executive time for the status stamp
  std::uint64_t status_version_ = 0;  // bumped on every change of the counts
  std::uint64_t published_version_ = ~0ULL;
};

}  // namespace moth::hil::dds
