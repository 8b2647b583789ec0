// The statics of the push/pull scenarios (hil/humanoid/push_pull_statics.h): the figures against
// what the robot files and the scenario give independently, and the tipping model against the
// ODE plant (the hand load at which a run's soles first reach their edge).
#include "hil/humanoid/push_pull_statics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "control/rbd/center_of_mass.h"
#include "control/rbd/data.h"
#include "control/rbd/urdf_loader.h"
#include "hil/humanoid/push_pull_tasks.h"
#include "tests/hil/humanoid/humanoid_test_util.h"

namespace moth::hil {
namespace {

namespace ht = humanoid_test;
constexpr double kG = 9.81;

struct Settled {
  Scenario scenario;
  PushPullShared* shared{nullptr};
};

// Loading settles the world (the builder does, for the statics warnings).
Settled settle(const std::string& path) {
  Settled out{load_scenario(path), nullptr};
  for (auto& task : out.scenario.tasks) {
    if (auto* plant = dynamic_cast<PlantTask*>(task.get())) out.shared = &plant->shared();
  }
  return out;
}

// The robot's mass and centre of mass from the rbd model at the settled joints and base pose,
// not from ODE's bodies.
void rbd_mass_and_com(const PushPullShared& shared, std::size_t r, double& mass_kg,
                      Eigen::Vector3d& com_W) {
  const control::rbd::Model model =
      control::rbd::load_urdf_file(shared.model.world.robots[r].urdf_path);
  control::rbd::Data data(model);
  const auto& in = shared.channels[r]->sensors;
  control::rbd::center_of_mass(model, data, in.q);
  com_W = data.com_W;
  mass_kg = 0.0;
  for (const auto& body : model.inertia) mass_kg += body.mass;
}

TEST(PushPullStatics, OneRobotPushTipsAtAThirdOfTheBreakaway) {
  Settled s = settle(ht::shipped("push-1robot.yaml"));
  ASSERT_NE(s.shared, nullptr);
  const PushPullStatics st = push_pull_statics(*s.shared);
  EXPECT_NEAR(st.object_weight_N, 25.0 * kG, 1e-9);
  EXPECT_NEAR(st.breakaway_force_N, 0.8 * 25.0 * kG, 1e-9);
  EXPECT_NEAR(st.sliding_force_N, 0.6 * 25.0 * kG, 1e-9);
  ASSERT_EQ(st.robots.size(), 1U);
  const RobotStatics& push = st.robots[0];
  double mass_kg = 0.0;
  Eigen::Vector3d com_W;
  rbd_mass_and_com(*s.shared, 0, mass_kg, com_W);
  EXPECT_NEAR(push.mass_kg, mass_kg, 1e-9);
  EXPECT_NEAR(push.com_x_m, com_W.x(), 1e-3);  // ODE's settled bodies against rbd's FK
  EXPECT_EQ(push.drive_sign_x, 1);
  // The heel: the r_sole / l_sole boxes reach 0.105 m behind the sole origins (hrp2.urdf).
  const auto& d = s.shared->world->robot_data(0);
  EXPECT_NEAR(push.tip_edge_x_m,
              std::min(d.right_foot.sole.p_W.x(), d.left_foot.sole.p_W.x()) - 0.105, 1e-3);
  EXPECT_NEAR(push.tipping_force_N, push.weight_N * push.com_lever_m / push.hand_height_m, 1e-9);
  EXPECT_GT(push.tipping_force_N, 60.0);
  EXPECT_LT(push.tipping_force_N, 90.0);
  EXPECT_TRUE(st.feet_hold);
  EXPECT_FALSE(st.robots_stand);
  EXPECT_DOUBLE_EQ(st.lift_for_friction_N, 0.0);
  // The lift the balance needs leaves it exactly at the edge with the share it must push.
  const double lift = st.lift_to_stand_N;
  const double moment_restoring = push.weight_N * push.com_lever_m + lift * push.hand_lever_m;
  EXPECT_NEAR(moment_restoring, 0.8 * (st.object_weight_N - lift) * push.hand_height_m, 1e-6);
  // Without lift, the grasps must pass the rest of the breakaway's moment: about 129 N m, more
  // than hrp2.urdf's two 20 N m wrist pitch joints (and the thesis' Fig. 3.9, about 38 N m a hand).
  EXPECT_NEAR(push.hand_moment_to_stand_Nm + push.weight_N * push.com_lever_m,
              st.breakaway_force_N * push.hand_height_m, 1e-6);
  // The heaviest box it pushes standing: its tipping force is mu_s of that box's weight.
  EXPECT_NEAR(st.max_object_mass_to_stand_kg * 0.8 * kG, push.tipping_force_N, 1e-9);
  EXPECT_GT(st.max_object_mass_to_stand_kg, 8.0);
  EXPECT_LT(st.max_object_mass_to_stand_kg, 11.0);
  EXPECT_NEAR(st.max_object_mass_feet_hold_kg, mass_kg, 1e-9);
  EXPECT_GT(push.hand_moment_to_stand_Nm, 100.0);
  EXPECT_LT(push.hand_moment_to_stand_Nm, 160.0);
}

TEST(PushPullStatics, TwoRobotsNeedToCarryA412NShareOfTheBox) {
  Settled s = settle(ht::shipped("push-pull-2robots-qp.yaml"));
  ASSERT_NE(s.shared, nullptr);
  const PushPullStatics st = push_pull_statics(*s.shared);
  ASSERT_EQ(st.robots.size(), 2U);
  double robots_kg = 0.0;
  for (std::size_t r = 0; r < 2; ++r) {
    double mass_kg = 0.0;
    Eigen::Vector3d com_W;
    rbd_mass_and_com(*s.shared, r, mass_kg, com_W);
    robots_kg += mass_kg;
  }
  EXPECT_NEAR(st.robots_weight_N, robots_kg * kG, 1e-9);
  EXPECT_NEAR(st.lift_for_friction_N, 0.5 * (200.0 - robots_kg) * kG, 1e-9);
  EXPECT_NEAR(st.lift_for_friction_N, 412.0, 1.0);  // HRP-2A and HRP-2, 58 kg each
  EXPECT_NEAR(st.max_object_mass_feet_hold_kg, robots_kg, 1e-9);
  // Each robot holds half the breakaway: the weaker (the puller, 57 N) bounds it at 2 x 57 N.
  const double weaker_N = std::min(st.robots[0].tipping_force_N, st.robots[1].tipping_force_N);
  EXPECT_NEAR(st.max_object_mass_to_stand_kg * 0.8 * kG, 2.0 * weaker_N, 1e-9);
  EXPECT_FALSE(st.feet_hold);
  EXPECT_FALSE(st.robots_stand);
  // Both drive +x: the pusher tips over its heels, the puller over its toes (it faces -x), and
  // the puller's hands reach beyond its toes, so a lift tips it further.
  EXPECT_EQ(st.robots[0].drive_sign_x, 1);
  EXPECT_EQ(st.robots[1].drive_sign_x, 1);
  EXPECT_GT(st.robots[0].hand_lever_m, 0.0);
  EXPECT_LT(st.robots[1].hand_lever_m, 0.0);
  EXPECT_GT(st.lift_to_stand_N, st.object_weight_N);
  for (const RobotStatics& robot : st.robots) {  // each its half of the breakaway
    EXPECT_NEAR(robot.hand_moment_to_stand_Nm + robot.weight_N * robot.com_lever_m,
                0.5 * st.breakaway_force_N * robot.hand_height_m, 1e-6)
        << robot.name;
  }
}

TEST(PushPullStatics, ALightObjectCanBeStartedStanding) {
  const std::string path =
      ht::scenario_copy("push-1robot.yaml", "statics-5kg.yaml", {{"mass_kg: 25", "mass_kg: 5"}});
  Settled s = settle(path);
  ASSERT_NE(s.shared, nullptr);
  const PushPullStatics st = push_pull_statics(*s.shared);
  EXPECT_NEAR(st.breakaway_force_N, 0.8 * 5.0 * kG, 1e-9);
  EXPECT_TRUE(st.feet_hold);
  EXPECT_TRUE(st.robots_stand);
  EXPECT_DOUBLE_EQ(st.lift_to_stand_N, 0.0);
  ASSERT_EQ(st.robots.size(), 1U);
  EXPECT_DOUBLE_EQ(st.robots[0].hand_moment_to_stand_Nm, 0.0);  // forces alone hold it
  // The same bound whatever the box: the robot's tipping force is mu_s of its weight.
  EXPECT_NEAR(st.max_object_mass_to_stand_kg * 0.8 * kG, st.robots[0].tipping_force_N, 1e-9);
  EXPECT_GE(st.max_object_mass_to_stand_kg, 5.0);  // consistent with robots_stand
}

// The keys of a loaded scenario's statics warnings.
std::vector<std::string> statics_warning_keys(const Scenario& scenario) {
  std::vector<std::string> keys;
  for (const ScenarioWarning& w : scenario.warnings) {
    if (w.key == kFeetCannotHold || w.key == kRobotsTip) keys.push_back(w.key);
  }
  return keys;
}

TEST(PushPullStatics, LoadingWarnsOfWhatCannotStand) {
  const Scenario two = load_scenario(ht::shipped("push-pull-2robots-qp.yaml"));
  EXPECT_EQ(statics_warning_keys(two), (std::vector<std::string>{kFeetCannotHold, kRobotsTip}));
  ASSERT_FALSE(two.warnings.empty());
  EXPECT_NE(two.warnings[0].message.find("unless they carry 412 N"), std::string::npos)
      << two.warnings[0].message;
  const Scenario push = load_scenario(ht::shipped("push-1robot.yaml"));
  EXPECT_EQ(statics_warning_keys(push), (std::vector<std::string>{kRobotsTip}));
  ASSERT_FALSE(push.warnings.empty());
  EXPECT_NE(push.warnings.back().message.find("carry 86 N of it; without lift, the grasps would "
                                              "have to pass up to 129 N m of pitch moment"),
            std::string::npos)
      << push.warnings.back().message;
  const Scenario light = load_scenario(ht::scenario_copy(
      "push-1robot.yaml", "statics-5kg-warn.yaml", {{"mass_kg: 25", "mass_kg: 5"}}));
  EXPECT_TRUE(statics_warning_keys(light).empty());
}

TEST(PushPullStatics, ANonPushPullScenarioHasNoPlant) {
  Settled s = settle(ht::shipped("hils2.yaml"));
  EXPECT_EQ(s.shared, nullptr);
}

// The ODE run's first cycle with every loaded sole's centre of pressure within 5 mm of its edge:
// the hands' horizontal load then against the model's tipping force at the hands' measured
// vertical load. The run is dynamic (the robot accelerates) and the model quasi-static, so the
// tolerance is 25 %; measured: push 45.7 N against 54.0 N, pull 51.8 N against 56.4 N.
void expect_tipping_as_the_plant(const std::string& file, const std::string& role) {
  SCOPED_TRACE(file);
  Settled s = settle(ht::shipped(file));
  ASSERT_NE(s.shared, nullptr);
  const PushPullStatics statics = push_pull_statics(*s.shared);
  const RobotStatics robot = statics.robots.at(0);
  const RunOutcome run = ht::run_file(ht::shipped(file), 0.4);
  const auto column = [&](const std::string& c) { return run.column(role + "_" + c); };
  const auto margin_r = column("cop_edge_margin_r_foot_m");
  const auto margin_l = column("cop_edge_margin_l_foot_m");
  const auto fx_r = column("f_r_hand_x_N"), fx_l = column("f_l_hand_x_N");
  const auto fz_r = column("f_r_hand_z_N"), fz_l = column("f_l_hand_z_N");
  std::size_t k = 0;
  // NaN: an unloaded foot; a row counts only with at least one loaded foot.
  const auto at_edge = [](double m) { return std::isnan(m) || m < 0.005; };
  const auto counts = [&](std::size_t i) {
    return (!std::isnan(margin_r[i]) || !std::isnan(margin_l[i])) && at_edge(margin_r[i]) &&
           at_edge(margin_l[i]);
  };
  while (k < margin_r.size() && !counts(k)) ++k;
  ASSERT_LT(k, margin_r.size()) << "the soles never reached their edges in 0.4 s";
  const double load_N = std::abs(fx_r[k] + fx_l[k]);
  const double model_N = tipping_force_N(robot, fz_r[k] + fz_l[k]);
  std::printf("%s: at the edge after %zu cycles with %.1f N of hand load; the model: %.1f N\n",
              file.c_str(), k, load_N, model_N);
  EXPECT_NEAR(load_N, model_N, 0.25 * model_N);
  // summary.json carries the same figures next to what the run did.
  EXPECT_NEAR(run.metrics.at("statics_tipping_force_" + role + "_N"), robot.tipping_force_N, 1e-9);
  EXPECT_NEAR(run.metrics.at("statics_hand_moment_to_stand_" + role + "_Nm"),
              robot.hand_moment_to_stand_Nm, 1e-9);
  EXPECT_NEAR(run.metrics.at("statics_max_object_mass_to_stand_kg"),
              statics.max_object_mass_to_stand_kg, 1e-9);
  EXPECT_NEAR(run.metrics.at("statics_max_object_mass_feet_hold_kg"),
              statics.max_object_mass_feet_hold_kg, 1e-9);
  EXPECT_NEAR(run.metrics.at("statics_breakaway_force_N"), 0.8 * 25.0 * kG, 1e-9);
}

TEST(PushPullStatics, TheTippingForceIsWhereThePlantsSolesReachTheirEdge) {
  expect_tipping_as_the_plant("push-1robot.yaml", "push");
  expect_tipping_as_the_plant("pull-1robot.yaml", "pull");
}

}  // namespace
}  // namespace moth::hil
