// The rig back-end factory seen from scenario files: the `rig:` key, a back-end without ground
// truth (the double of fake_rig_backend.h, registered as "test-no-truth"), and what each
// scenario kind does with it.
#include "hil/space/rig_backend_factory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "fake_rig_backend.h"
#include "hil/catalog/catalog.h"
#include "hil/scenario/run_stepped.h"
#include "space_test_util.h"
#include "tests/common/scenario_load_error.h"

namespace moth::hil {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// A truthless back-end whose tables answer a command two cycles later (what the frame path
// will bring: out in cycle k, latched at SYNC k+1, answered in k+2), no lag.
constexpr int kFakeDelayCycles = 2;

std::unique_ptr<RigBackend> make_fake(config::Map&, config::Map*, const config::Document&,
                                      const RigBackendRequest& request) {
  return std::make_unique<rig_test::FakeRigBackend>(request.parts.slave_arm, kFakeDelayCycles,
                                                    "test-no-truth");
}

void register_fake_once() {
  static const bool registered = [] {
    add_rig_backend({"test-no-truth", &make_fake, "test double without ground truth"});
    return true;
  }();
  (void)registered;
}

std::string load_error(const std::string& path) { return moth::test::scenario_load_error(path); }

const std::string kCorOnFake =
    "name: cor-fake\n"
    "kind: cor_collision\n"
    "duration_s: 1.5\n"
    "payload: {mass_kg: 300, inertia_kgm2: [4.482, 4.560, 4.566]}\n"
    "contact: {axis: x, natural_frequency_hz: 3.0, gap_m: 0.01}\n"
    "compensation: {mode: \"off\"}\n"
    "rig: {backend: test-no-truth}\n";

TEST(RigBackendFactory, AMetricThatNeedsGroundTruthIsAConfigErrorOnABackEndWithout) {
  register_fake_once();
  const std::string path = space_test::write_temp("cor-fake.yaml", kCorOnFake);
  EXPECT_THAT(load_error(path),
              AllOf(HasSubstr("cor-fake.yaml:7:6: rig: metric cor_predicted needs the "
                              "simulator's ground truth (the tables' true response delay)"),
                    HasSubstr("back-end 'test-no-truth' does not have")));
}

TEST(RigBackendFactory, TheCalibrationRunsOnABackEndWithoutTruthAndIdentifiesItsDelay) {
  // Short sweeps (5 s), no encoder noise: the fake's pure 2-cycle delay is identified exactly,
  // and no comparison with a truth the back-end does not have is reported.
  register_fake_once();
  const std::string path = space_test::write_temp(
      "calibration-fake.yaml",
      "kind: table_calibration\n"
      "duration_s: 11.5\n"
      "rig: {backend: test-no-truth}\n"
      "excitation: {amplitude_m: 0.002, f_start_hz: 0.2, f_end_hz: 8, sweep_s: 5, settle_s: 0.5}\n"
      "measurement_noise_m: 0\n"
      "fit: {max_delay_ms: 20}\n");
  Scenario scenario = load_scenario(path);
  const RunOutcome out = run_stepped(scenario);
  ASSERT_EQ(out.result.state, rt::State::kStopped) << out.result.fault;
  EXPECT_EQ(out.result.rt_allocations, 0u);
  EXPECT_NEAR(out.metrics.at("identified_delay_s"), 0.002, 1e-6);
  EXPECT_NEAR(out.metrics.at("identified_hexa_delay_s"), 0.002, 1e-6);
  EXPECT_GT(out.metrics.at("fit_percent"), 99.9);
  for (const char* truth_metric :
       {"true_delay_s", "delay_error_percent", "true_hexa_delay_s", "hexa_delay_error_percent"}) {
    EXPECT_FALSE(out.metrics.has(truth_metric)) << truth_metric;
  }
}

TEST(RigBackendFactory, SimulatedIsTheDefaultAndGivesTheSameRun) {
  const std::string plain = space_test::scenario_copy("cor-uncompensated.yaml", "cor-plain.yaml");
  const std::string named = space_test::scenario_copy(
      "cor-uncompensated.yaml", "cor-named.yaml",
      {{"throw_speed_mps: 0.05", "throw_speed_mps: 0.05\nrig: {backend: simulated}"}});
  Scenario a = load_scenario(plain);
  Scenario b = load_scenario(named);
  const RunOutcome run_a = run_stepped(a);
  const RunOutcome run_b = run_stepped(b);
  ASSERT_EQ(run_b.result.state, rt::State::kStopped) << run_b.result.fault;
  EXPECT_EQ(run_a.metrics.entries(), run_b.metrics.entries());
  EXPECT_GT(run_b.metrics.at("cor_predicted"), 1.2);  // with the simulator's true delay
}

TEST(RigBackendFactory, AnUnknownBackEndIsRefusedNamingTheKnownOnes) {
  const std::string path = space_test::scenario_copy(
      "cor-uncompensated.yaml", "cor-bad-backend.yaml",
      {{"throw_speed_mps: 0.05", "throw_speed_mps: 0.05\nrig: {backend: ethercat}"}});
  const std::string error = load_error(path);
  EXPECT_THAT(error,
              AllOf(HasSubstr("rig.backend"), HasSubstr("simulated"), HasSubstr("ethercat")));
  // One mistake, one error: the simulated default still reads `tables:` (no "unknown key").
  EXPECT_THAT(error, Not(HasSubstr("tables")));
}

TEST(RigBackendFactory, TheCanBackEndWithoutInterfacesIsAConfigErrorAndCorNeedsTruth) {
  // `can` needs moth run --can; a cor scenario on it would also need the simulator's truth.
  const std::string hils = space_test::scenario_copy(
      "hils1.yaml", "hils1-can.yaml", {{"rig: {file: ", "rig: {backend: can, file: "}});
  EXPECT_THAT(load_error(hils),
              HasSubstr("back-end 'can' needs the CAN interfaces: moth run --can"));
  set_rig_can_interfaces({"vcan0", "vcan1", "vcan2", "vcan3", "vcan4"});
  const std::string cor = space_test::scenario_copy("cor-uncompensated.yaml", "cor-can.yaml");
  const std::string error = load_error(cor);
  set_rig_can_interfaces({});
  EXPECT_THAT(error, AllOf(HasSubstr("cor_predicted"), HasSubstr("back-end 'can'")));
  // The wrong number of interfaces for the rig's five buses.
  set_rig_can_interfaces({"vcan0", "vcan1"});
  const std::string count = load_error(hils);
  set_rig_can_interfaces({});
  EXPECT_THAT(count,
              HasSubstr("has 5 buses (xy, hexa-a, hexa-b, hexa-c, slave), got 2 interfaces"));
}

TEST(RigBackendFactory, ABackEndNameCanBeRegisteredOnce) {
  register_fake_once();
  EXPECT_THROW(add_rig_backend({"simulated", &make_fake, "again"}), std::logic_error);
}

}  // namespace
}  // namespace moth::hil
