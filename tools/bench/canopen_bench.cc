// moth_bench_canopen: per-cycle cost of the CANopen drivers: the PDO codec (CSP RPDO encode,
// TPDO decode), one CSP axis cycle (TPDO in, checks, RPDO out), a device node answering a SYNC
// (latch, 402 state machine, TPDO), and the HEXA table's cycle (six axes, IK for the command,
// warm-started FK for the measurement).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "drivers/axis/csp_axis.h"
#include "drivers/can/in_process_bus.h"
#include "drivers/canopen/cob_id.h"
#include "drivers/canopen/device_node.h"
#include "drivers/canopen/pdo.h"
#include "drivers/canopen/sync.h"
#include "drivers/hexa_table/hexa_table.h"

namespace {

using namespace moth::drivers;

canopen::PdoMapping csp_rpdo() {
  const canopen::PdoEntry entries[] = {{0x6040, 0, 16, false}, {0x607A, 0, 32, true}};
  return canopen::make_pdo_mapping("RPDO1", 0x201, 1, entries);
}

void BM_PdoEncode(benchmark::State& state) {
  const canopen::PdoMapping mapping = csp_rpdo();
  can::CanFrame frame;
  std::int64_t k = 0;
  for (auto _ : state) {
    const std::array<std::int64_t, 2> values{0x000F, -123456 + (k++ & 0xFF)};
    benchmark::DoNotOptimize(canopen::encode_pdo(mapping, values, frame));
    benchmark::DoNotOptimize(frame);
  }
}
BENCHMARK(BM_PdoEncode);

void BM_PdoDecode(benchmark::State& state) {
  const canopen::PdoMapping mapping = csp_rpdo();
  can::CanFrame frame;
  (void)canopen::encode_pdo(mapping, std::array<std::int64_t, 2>{0x1237, -123456}, frame);
  std::array<std::int64_t, 2> values{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(canopen::decode_pdo(mapping, frame, values));
    benchmark::DoNotOptimize(values);
  }
}
BENCHMARK(BM_PdoDecode);

CspAxisModel linear_axis(std::uint8_t node) {
  CspAxisModel model;
  model.name = "x";
  model.node_id = node;
  model.max_following_error = 1.0;
  return model;
}

// One axis cycle after arming: the TPDO (statusword Operation enabled, position), update, command.
void BM_CspAxisCycle(benchmark::State& state) {
  CspAxis axis(linear_axis(1));
  axis.arm(0);
  can::CanFrame tpdo = canopen::make_frame(0x181, 6);
  canopen::put_u16(&tpdo.data[0], 0x1237);
  AxisFeedback feedback;
  can::CanFrame rpdo;
  std::int64_t now = 0;
  for (auto _ : state) {
    now += 1'000'000;
    axis.on_frame(tpdo, now);
    benchmark::DoNotOptimize(axis.update(now, feedback));
    benchmark::DoNotOptimize(axis.command(0.0, rpdo));
    // Keep the heartbeat alive so that the axis stays healthy over any run length.
    can::CanFrame beat = canopen::make_frame(0x701, 1);
    beat.data[0] = 0x05;
    axis.on_frame(beat, now);
  }
}
BENCHMARK(BM_CspAxisCycle);

// A device node answering one SYNC: latch the RPDO, step the 402 machine, send the TPDO.
void BM_DeviceNodeSync(benchmark::State& state) {
  std::vector<can::EndpointConfig> endpoints(2);
  endpoints[0].queue_capacity = 1024;
  can::InProcessBus bus(endpoints);
  canopen::DeviceNodeConfig config;
  config.node_id = 1;
  canopen::DeviceNode node(config, bus.endpoint(1));
  node.power_on(0);
  node.on_frame(canopen::make_nmt_command(canopen::NmtCommand::kStart, 1), 0);
  canopen::SyncProducer sync;
  can::CanFrame rpdo = canopen::make_frame(0x201, 6);
  canopen::put_u16(&rpdo.data[0], 0x000F);
  std::array<can::CanFrame, 64> sink{};
  int k = 0;
  for (auto _ : state) {
    node.on_frame(rpdo, 0);
    node.on_frame(sync.next_frame(), 0);
    if (++k % 512 == 0) {
      state.PauseTiming();
      while (bus.endpoint(0).receive(sink).count > 0) {
      }
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_DeviceNodeSync);

// The HEXA table's cycle: six TPDOs in, FK warm-started, IK for the next pose, six RPDOs.
void BM_HexaTableCycle(benchmark::State& state) {
  CspAxisModel crank;
  crank.unit = "rad";
  crank.counts_per_unit = 1048576.0 / (2.0 * 3.14159265358979323846);
  crank.max_step_per_cycle = 0.01;
  crank.max_following_error = 10.0;
  const HexaTableModel model = make_hexa_table_model(make_symmetric_hexa_geometry(), crank, 1);
  HexaTable table(model);
  for (int i = 0; i < kHexaArms; ++i) table.axis(i).arm(0);
  (void)table.arm();
  constexpr int kCycles = 1000;
  std::vector<HexaPose> poses(kCycles);
  std::vector<std::array<can::CanFrame, kHexaArms>> tpdos(kCycles);
  for (int k = 0; k < kCycles; ++k) {
    const double s = 2.0 * 3.14159265358979323846 * k / kCycles;
    HexaPose pose = model.geometry.home;
    pose.p_BP_m += Eigen::Vector3d(0.002 * std::sin(s), 0.002 * (1 - std::cos(s)), 0.0);
    poses[static_cast<std::size_t>(k)] = pose;
    CrankAngles angles;
    (void)inverse_kinematics(model.geometry, pose, angles);
    for (int i = 0; i < kHexaArms; ++i) {
      can::CanFrame& f = tpdos[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
      f = canopen::make_frame(0x181 + static_cast<std::uint32_t>(i), 6);
      canopen::put_u16(&f.data[0], 0x1237);
      canopen::put_u32(&f.data[2], static_cast<std::uint32_t>(static_cast<std::int32_t>(
                                       std::llround(angles[i] * crank.counts_per_unit))));
    }
  }
  HexaMeasurement measurement;
  std::array<can::CanFrame, kHexaArms> rpdos{};
  std::int64_t now = 0;
  int k = 0;
  for (auto _ : state) {
    now += 1'000'000;
    const auto idx = static_cast<std::size_t>(k);
    for (const can::CanFrame& f : tpdos[idx]) table.on_frame(f, now);
    for (int i = 0; i < kHexaArms; ++i) {
      can::CanFrame beat = canopen::make_frame(0x701 + static_cast<std::uint32_t>(i), 1);
      beat.data[0] = 0x05;
      table.on_frame(beat, now);
    }
    benchmark::DoNotOptimize(table.update(now, measurement));
    benchmark::DoNotOptimize(table.command(poses[(idx + 1) % kCycles], rpdos));
    k = (k + 1) % kCycles;
  }
}
BENCHMARK(BM_HexaTableCycle);

}  // namespace

BENCHMARK_MAIN();
