#pragma once
// Publication of a run's state over DDS, entirely off the RT thread.
//
// The publisher is one row consumer of the executive ("dds", rt/core/row_fanout.h): the cycle
// copies each logged row into the consumer's own ring (>= ExecutiveConfig::row_buffer_s of
// rows), which is the only RT-side cost; no lock, allocation or DDS call is added to the cycle.
// The publisher's thread drains that ring and, for each topic of the publication table whose
// every signal is in the row, fills the message from the row and calls dds_write, every n-th
// row (the topic's rate). header.stamp is the row's cycle time. Besides the table's topics it
// writes the executive's own (fixed names):
//   /moth/executive/state        moth_msgs/ExecutiveState   RELIABLE, TRANSIENT_LOCAL, on change
//   /moth/executive/cycle_stats  moth_msgs/CycleStats       state stream, status.cycle_stats_hz
//   /moth/diagnostics            diagnostic_msgs/DiagnosticArray  RELIABLE, TRANSIENT_LOCAL,
//                                status.diagnostics_hz: executive, cycle, publisher, operator
// Lost snapshots (rows the ring had no room for: real-time clock only; the stepped clock waits)
// are counted by the ring and published in CycleStats.rows_lost and the diagnostics.
#include <dds/dds.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "hil/dds/publication_config.h"
#include "rt/core/executive.h"

namespace moth::hil::dds {

class OperatorInputSubscriber;

struct TopicReport {
  std::string ros_name;
  std::string type;  // ROS spelling
  double rate_hz{};  // actual: row rate / every n rows
  std::uint64_t written{};
  std::uint64_t write_errors{};
};

struct SkippedTopic {
  std::string ros_name;
  std::string missing_signal;  // the first signal of the entry the run does not log
};

class StatePublisher {
 public:
  // Non-RT, after executive.configure() and before run(): binds the table to the row's signals,
  // creates the writers and registers the row consumer "dds". `op` (may be null) is reported in
  // the diagnostics. Throws std::runtime_error when a writer cannot be created.
  StatePublisher(dds_entity_t participant, const PublicationConfig& config,
                 rt::Executive& executive, const OperatorInputSubscriber* op = nullptr);
  ~StatePublisher();
  StatePublisher(const StatePublisher&) = delete;
  StatePublisher& operator=(const StatePublisher&) = delete;

  // Starts the publishing thread (it must run while the executive runs: in stepped mode a full
  // ring makes the cycle wait for it).
  void start();
  // After run() has returned: waits for the thread to drain the last rows and stop. The ring
  // belongs to the executive; nothing touches it after this.
  void join();
  // After join(): the final ExecutiveState (with the fault text) and diagnostics.
  void publish_final(const rt::RunResult& result);

  [[nodiscard]] std::vector<TopicReport> topics() const;
  [[nodiscard]] const std::vector<SkippedTopic>& skipped() const noexcept { return skipped_; }
  // Rows taken from the ring, and rows the ring dropped (lost snapshots); final after join().
  [[nodiscard]] std::uint64_t rows_read() const noexcept {
    return rows_read_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::uint64_t rows_lost() const noexcept {
    return rows_lost_.load(std::memory_order_relaxed);
  }

  struct Bound;  // one table topic bound to the row (state_publisher.cc)

 private:
  // What the status topics report of the executive, taken while it exists.
  struct ExecutiveSnapshot {
    rt::StatsSummary latency{}, compute{};
    std::uint64_t cycles{}, overruns{}, missed_slots{};
  };
  [[nodiscard]] ExecutiveSnapshot snapshot() const;
  void thread_main();
  void publish_row(const rt::RowView& row);
  void publish_state(const char* state, const std::string& fault, double time_s);
  void publish_cycle_stats(const ExecutiveSnapshot& s, std::uint64_t cycle, double time_s);
  void publish_diagnostics(const ExecutiveSnapshot& s, double time_s, const char* state,
                           const std::string& fault);

  rt::Executive& executive_;
  const OperatorInputSubscriber* operator_;
  PublicationConfig config_;
  rt::RowConsumer* consumer_ = nullptr;
  std::vector<std::unique_ptr<Bound>> bound_;
  std::vector<SkippedTopic> skipped_;
  dds_entity_t state_writer_ = 0;
  dds_entity_t stats_writer_ = 0;
  dds_entity_t diagnostics_writer_ = 0;
  double period_s_{};
  double row_rate_hz_{};
  std::uint64_t rows_seen_ = 0;  // publisher thread
  std::uint64_t last_cycle_ = 0;
  double last_time_s_ = 0.0;
  std::atomic<std::uint64_t> rows_read_{0};
  std::atomic<std::uint64_t> rows_lost_{0};
  ExecutiveSnapshot final_{};  // taken by join(), for publish_final()
  std::thread thread_;
};

}  // namespace moth::hil::dds
