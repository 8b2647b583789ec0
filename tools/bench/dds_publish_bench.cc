// moth_bench_dds_publish: what publishing over DDS costs the RT cycle, and what it costs the
// publisher's thread.
//   moth_bench_dds_publish [--benchmark_repetitions=5]
//
// The RT side of a publish is the row fan-out's copy of the cycle's row into the DDS
// publisher's ring (rt/core/row_fanout.h): the cycle makes no DDS call. BM_RtSidePublish times
// that push, for a row as wide as hils2's (the real scenario configured), while a thread drains
// the ring and writes what moth's publisher writes for hils2 per row (11 state topics: here 11
// WrenchStamped writes of the row's values to a loopback domain with a matched reader in a second
// participant), so the ring's slots and indices are shared with a busy core as in a run. As in
// moth_bench_row_fanout, the producer waits (untimed) while the ring is more than half full; only
// the push is timed (manual time: two steady_clock reads, some 40 ns, are included).
// BM_PublisherThreadPerRow times those 11 dds_write calls on one thread: the non-RT budget per
// row (it must stay well below the 1 ms period, or a real-time run loses snapshots).
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/catalog/catalog.h"
#include "hil/dds/embedded_config.h"
#include "hil/dds/qos.h"
#include "hil/dds/stamp.h"
#include "rt/core/executive.h"
#include "rt/core/row_fanout.h"

namespace {

using namespace moth;

constexpr dds_domainid_t kBenchDomain = 231;  // apart from moth's default 0 and the tests' 1..200
constexpr int kTopics = 11;

// Run from the source tree, or set MOTH_SOURCE_DIR (as moth_bench_teleop).
std::size_t hils2_signals() {
  const char* root = std::getenv("MOTH_SOURCE_DIR");
  hil::Scenario scenario = hil::load_scenario(std::string(root != nullptr ? root : ".") +
                                              "/config/scenarios/hils2.yaml");
  std::vector<rt::Task*> tasks;
  for (auto& t : scenario.tasks) tasks.push_back(t.get());
  rt::Executive executive(scenario.executive, tasks);
  executive.configure();
  return executive.signals().size();
}

struct Domain {
  dds_entity_t domain = 0, pub = 0, sub = 0;
  std::vector<dds_entity_t> writers;
  Domain() {
    domain = dds_create_domain(kBenchDomain, hil::dds::kEmbeddedLoopbackXml);
    pub = dds_create_participant(kBenchDomain, nullptr, nullptr);
    sub = dds_create_participant(kBenchDomain, nullptr, nullptr);
    const hil::dds::UniqueQos qos(hil::dds::state_stream_qos());
    for (int i = 0; i < kTopics; ++i) {
      const std::string name = "rt/moth/bench/t" + std::to_string(i);
      writers.push_back(
          dds_create_writer(pub,
                            dds_create_topic(pub, &geometry_msgs_msg_dds__WrenchStamped__desc,
                                             name.c_str(), nullptr, nullptr),
                            qos.get(), nullptr));
      (void)dds_create_reader(sub,
                              dds_create_topic(sub, &geometry_msgs_msg_dds__WrenchStamped__desc,
                                               name.c_str(), nullptr, nullptr),
                              qos.get(), nullptr);
    }
    // Matched before timing starts.
    for (auto w : writers) {
      for (int k = 0; k < 2000; ++k) {
        dds_publication_matched_status_t s{};
        dds_get_publication_matched_status(w, &s);
        if (s.current_count > 0) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
  }
  ~Domain() { dds_delete(domain); }
  void write_row(const rt::RowView& row) const {
    static char frame[] = "world";
    for (int i = 0; i < kTopics; ++i) {
      geometry_msgs_msg_dds__WrenchStamped_ m{};
      hil::dds::set_stamp(m.header, row.time_s, frame);
      const auto& v = row.values;
      const std::size_t o = static_cast<std::size_t>(i * 6) % (v.size() - 6);
      m.wrench.force = {v[o], v[o + 1], v[o + 2]};
      m.wrench.torque = {v[o + 3], v[o + 4], v[o + 5]};
      (void)dds_write(writers[static_cast<std::size_t>(i)], &m);
    }
  }
};

void BM_RtSidePublish(benchmark::State& state) {
  const std::size_t width = hils2_signals();
  rt::SignalRegistry signals;
  std::vector<double*> slots;
  for (std::size_t i = 0; i < width; ++i) slots.push_back(signals.add("s" + std::to_string(i)));
  signals.freeze();
  rt::RowFanout fanout;
  fanout.configure(signals, 1000);
  rt::RowConsumer& consumer = fanout.add("dds");
  Domain dds;
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    while (!done.load(std::memory_order_relaxed)) {
      if (consumer.drain([&](const rt::RowView& row) { dds.write_row(row); }) == 0) {
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    }
  });
  std::uint64_t cycle = 0;
  const std::size_t half = consumer.capacity_rows() / 2;
  for (auto _ : state) {
    for (std::size_t i = 0; i < slots.size(); ++i) *slots[i] = static_cast<double>(cycle + i);
    while (consumer.rows_waiting() > half) std::this_thread::yield();
    // Manual time around the push alone (PauseTiming/ResumeTiming would add their own cost).
    const auto t0 = std::chrono::steady_clock::now();
    fanout.push(cycle, 1e-3 * static_cast<double>(cycle), /*wait_for_room=*/false);
    const auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
    ++cycle;
  }
  done.store(true);
  publisher.join();
  state.counters["signals"] = static_cast<double>(width);
  state.counters["lost"] = static_cast<double>(consumer.rows_lost());
}
BENCHMARK(BM_RtSidePublish)->Iterations(20000)->UseManualTime()->Unit(benchmark::kNanosecond);

void BM_PublisherThreadPerRow(benchmark::State& state) {
  Domain dds;
  std::vector<double> values(96, 1.5);
  rt::RowView row{0, 0.0, values};
  for (auto _ : state) {
    row.time_s += 1e-3;
    dds.write_row(row);
  }
  state.counters["writes_per_row"] = kTopics;
}
BENCHMARK(BM_PublisherThreadPerRow)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
