// moth_bench_dds_latency: the latency of a WrenchStamped from one process to another over the
// loopback interface, with moth's shipped configuration (config/dds/loopback.xml) and state
// stream QoS.
//   moth_bench_dds_latency [--benchmark_repetitions=5]
//
// The program forks before any DDS call: the child echoes every sample of rt/moth/bench/ping
// back on rt/moth/bench/pong; the parent times write(ping) -> pong taken (woken by a waitset),
// i.e. two one-way trips through Cyclone's send path, the kernel's loopback and the receive
// thread. one_way_us = round trip / 2. The child is ended by the parent (SIGTERM) or
// when the parent is gone.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>

#include "geometry_msgs/msg/WrenchStamped.h"
#include "hil/dds/embedded_config.h"
#include "hil/dds/qos.h"

namespace {

using namespace moth;

constexpr dds_domainid_t kBenchDomain = 232;

struct Side {
  dds_entity_t domain = 0, participant = 0, reader = 0, writer = 0, waitset = 0;
  Side(const char* read_topic, const char* write_topic) {
    domain = dds_create_domain(kBenchDomain, hil::dds::kEmbeddedLoopbackXml);
    participant = dds_create_participant(kBenchDomain, nullptr, nullptr);
    const hil::dds::UniqueQos qos(hil::dds::state_stream_qos());
    reader =
        dds_create_reader(participant,
                          dds_create_topic(participant, &geometry_msgs_msg_dds__WrenchStamped__desc,
                                           read_topic, nullptr, nullptr),
                          qos.get(), nullptr);
    writer =
        dds_create_writer(participant,
                          dds_create_topic(participant, &geometry_msgs_msg_dds__WrenchStamped__desc,
                                           write_topic, nullptr, nullptr),
                          qos.get(), nullptr);
    waitset = dds_create_waitset(participant);
    dds_waitset_attach(waitset, dds_create_readcondition(reader, DDS_ANY_STATE), 0);
  }
  ~Side() { dds_delete(domain); }
  // Waits up to timeout for one sample; its force.x, or NaN on a timeout.
  double take(dds_duration_t timeout) const {
    for (;;) {
      void* samples[1] = {};
      dds_sample_info_t info;
      const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
      if (n > 0) {
        const double x =
            static_cast<geometry_msgs_msg_dds__WrenchStamped_*>(samples[0])->wrench.force.x;
        const bool valid = info.valid_data;
        dds_return_loan(reader, samples, n);
        if (valid) return x;
        continue;
      }
      if (dds_waitset_wait(waitset, nullptr, 0, timeout) <= 0) return std::nan("");
    }
  }
  void send(double x) const {
    static char frame[] = "bench";
    geometry_msgs_msg_dds__WrenchStamped_ m{};
    m.header.frame_id = frame;
    m.wrench.force.x = x;
    dds_write(writer, &m);
  }
};

[[noreturn]] void echo_child() {
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  Side side("rt/moth/bench/ping", "rt/moth/bench/pong");
  for (;;) {
    const double x = side.take(DDS_SECS(1));
    if (!std::isnan(x)) side.send(x);
    if (getppid() == 1) break;
  }
  _exit(0);
}

void BM_LoopbackRoundTrip(benchmark::State& state) {
  Side side("rt/moth/bench/pong", "rt/moth/bench/ping");
  // Until the echo has matched both ways: ping until a pong comes back.
  for (int i = 0; i < 1000 && std::isnan(side.take(0)); ++i) {
    side.send(0.5);
    if (!std::isnan(side.take(DDS_MSECS(10)))) break;
  }
  while (!std::isnan(side.take(DDS_MSECS(50)))) {
  }
  double sequence = 1;
  std::uint64_t lost = 0;
  for (auto _ : state) {
    side.send(sequence);
    double got = side.take(DDS_MSECS(100));
    while (!std::isnan(got) && got < sequence) got = side.take(DDS_MSECS(100));  // a late one
    if (std::isnan(got)) ++lost;
    sequence += 1;
  }
  // Inverted rate: elapsed seconds / (2e-6 * iterations) = microseconds per one-way trip.
  state.counters["one_way_us"] =
      benchmark::Counter(2e-6 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["lost"] = static_cast<double>(lost);
}
BENCHMARK(BM_LoopbackRoundTrip)->Unit(benchmark::kMicrosecond)->UseRealTime()->Iterations(5000);

}  // namespace

int main(int argc, char** argv) {
  const pid_t child = fork();
  if (child == 0) echo_child();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  kill(child, SIGTERM);
  waitpid(child, nullptr, 0);
  return 0;
}
