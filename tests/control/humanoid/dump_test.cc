// Every QP generator records its QPs in the .qpd format (control/qp README, "Dump format"), and
// the solver replays them: the recorded cycles of a push by HRP-2A and a pull by HRP-2 (p_r =
// FK(phi_ref) +- 0.025 m, §4.3.1, closed by the kinematic plant). The shipped dumps under
// tests/data/ replay without failure, warm and cold.
//   MOTH_WRITE_HUMANOID_DUMPS=1 build/ci/tests/control/humanoid/control_humanoid_dump_test
// rewrites tests/data/humanoid_*.qpd from the current code.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "control/qp/replay.h"
#include "humanoid_test_util.h"

namespace moth::control::humanoid::testing {
namespace {

struct DumpCase {
  const char* file;  // under tests/data/
  const char* robot;
  GeneratorKind kind;
  double offset_m;  // p_hand,off along x: + push, - pull
};

const DumpCase kCases[] = {
    {"humanoid_qp_hrp2a_push.qpd", "hrp2a", GeneratorKind::kQp, 0.025},
    {"humanoid_qp_hrp2_pull.qpd", "hrp2", GeneratorKind::kQp, -0.025},
    {"humanoid_qp_nojt_hrp2a_push.qpd", "hrp2a", GeneratorKind::kQpNoJointTorque, 0.025},
    {"humanoid_qp_cone_hrp2_pull.qpd", "hrp2", GeneratorKind::kQpFrictionCone, -0.025},
};

std::string data_path(const char* file) {
  return std::string(MOTH_SOURCE_DIR) + "/tests/data/" + file;
}

// 300 cycles from standing; records cycles 0-3 and every 50th after them (10 instances).
std::size_t record(const DumpCase& c, const std::string& path) {
  GeneratorConfig config = config_of(c.kind);
  config.hand_ref_from_command = true;
  config.hand_ref_offset_m = Vector3(c.offset_m, 0.0, 0.0);
  config.dump = DumpSchedule{4, 50, 10};
  const GeneratorModel model = make_model(c.robot, config);
  GeneratorData data(model);
  GeneratorIn in(model);
  GeneratorOut out(model);
  standing_state(model, in);
  KinematicPlant plant(model);
  for (int k = 0; k < 300; ++k) {
    step(model, data, in, out);
    EXPECT_EQ(out.status, qp::QpStatus::kOptimal) << c.file << " cycle " << k;
    plant.step(model, out, in);
  }
  return write_recorded_qps(model, data, path,
                            std::string("offline ") + (c.offset_m > 0 ? "push" : "pull") +
                                " from standing, kinematic plant, cycles 0-3 and every 50th");
}

class HumanoidDump : public ::testing::TestWithParam<DumpCase> {};

TEST_P(HumanoidDump, RecordedQpsReplay) {
  const DumpCase& c = GetParam();
  const bool rewrite = std::getenv("MOTH_WRITE_HUMANOID_DUMPS") != nullptr;
  const std::string path =
      rewrite ? data_path(c.file)
              : (std::filesystem::temp_directory_path() / (std::string("moth_") + c.file)).string();
  EXPECT_EQ(record(c, path), 10u);
  const auto instances = qp::read_dump(path);
  ASSERT_EQ(instances.size(), 10u);
  for (bool warm : {true, false}) {
    qp::ReplayOptions options;
    options.warm = warm;
    const qp::ReplayReport r = qp::replay(instances, options);
    EXPECT_EQ(r.failures, 0) << (warm ? "warm" : "cold");
    EXPECT_EQ(r.status_mismatches, 0);
    EXPECT_EQ(r.compared, 10);
    // The generator solved with the structured factor, the replay factorises the dense H.
    EXPECT_LE(r.max_deviation, 1e-6) << (warm ? "warm" : "cold");
  }
  if (!rewrite) std::filesystem::remove(path);
}

TEST_P(HumanoidDump, ShippedDumpReplays) {
  const auto instances = qp::read_dump(data_path(GetParam().file));
  ASSERT_EQ(instances.size(), 10u);
  for (bool warm : {true, false}) {
    qp::ReplayOptions options;
    options.warm = warm;
    const qp::ReplayReport r = qp::replay(instances, options);
    EXPECT_EQ(r.failures, 0);
    EXPECT_EQ(r.status_mismatches, 0);
    EXPECT_LE(r.max_deviation, 1e-6);
  }
}

// The scenarios' own QPs (`moth qp dump config/scenarios/NAME.yaml --out tests/data`: the exact
// QP of generator cycles 0, 1 and every 500th of 2 s stepped, in the ODE loop), infeasible ones
// included with their status. The solver must reach the recorded status on every one and the
// recorded solution on the optimal ones.
class ScenarioDump : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioDump, ReplaysToTheRecordedStatusAndSolution) {
  const auto instances = qp::read_dump(data_path(GetParam()));
  ASSERT_EQ(instances.size(), 6u);
  int not_optimal = 0;
  for (const auto& instance : instances) {
    ASSERT_TRUE(instance.has_solution);
    if (instance.status != qp::QpStatus::kOptimal) ++not_optimal;
  }
  for (bool warm : {true, false}) {
    qp::ReplayOptions options;
    options.warm = warm;
    const qp::ReplayReport r = qp::replay(instances, options);
    EXPECT_EQ(r.status_mismatches, 0) << (warm ? "warm" : "cold");
    EXPECT_EQ(r.failures, not_optimal) << (warm ? "warm" : "cold");
    EXPECT_EQ(r.compared, 6);
    EXPECT_LE(r.max_deviation, 1e-6) << (warm ? "warm" : "cold");
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioDump,
                         ::testing::Values("push-1robot-push.qpd", "pull-1robot-pull.qpd",
                                           "push-pull-2robots-qp-push.qpd",
                                           "push-pull-2robots-qp-pull.qpd",
                                           "push-pull-2robots-qp-nojt-push.qpd",
                                           "push-pull-2robots-qp-nojt-pull.qpd"),
                         [](const auto& param_info) {
                           std::string s = param_info.param;
                           s = s.substr(0, s.find('.'));
                           for (char& ch : s) ch = ch == '-' ? '_' : ch;
                           return s;
                         });

INSTANTIATE_TEST_SUITE_P(Dumps, HumanoidDump, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) {
                           std::string s = param_info.param.file;
                           s = s.substr(0, s.find('.'));
                           return s;
                         });

}  // namespace
}  // namespace moth::control::humanoid::testing
