// moth statics SCENARIO: whether a push/pull scenario (kind push_pull) can stand, before it
// runs: the world is built and settled as `moth run` does (settle_s with phi_ref = q0), then
// the object's breakaway force is set against what the robots' feet can hold and each robot's
// tipping force (hil/humanoid/push_pull_statics.h has the model). One "key: value" line per
// figure, units in the keys, so scripts can read it. Exit 0 printed, 2 bad input (a config
// error, a scenario of another kind).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "hil/catalog/catalog.h"
#include "hil/humanoid/push_pull_statics.h"
#include "hil/humanoid/push_pull_tasks.h"
#include "tools/cli/command_errors.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

const char* yes_no(bool b) { return b ? "yes" : "no"; }

int print_statics(const std::string& path) {
  hil::Scenario scenario = hil::load_scenario(path);
  hil::PlantTask* plant = nullptr;
  for (auto& task : scenario.tasks) {
    if (auto* p = dynamic_cast<hil::PlantTask*>(task.get())) plant = p;
  }
  if (plant == nullptr) {
    std::fprintf(stderr, "moth statics: %s is not a push/pull scenario (kind push_pull)\n",
                 path.c_str());
    return 2;
  }
  const hil::PushPullShared& shared = plant->shared();
  const hil::PushPullStatics& s = shared.statics;  // computed at load, on the settled world
  std::printf(
      "moth statics %s: quasi-static, after %.2f s of settling (sagittal plane, world x; "
      "no vertical hand force, no dynamics)\n",
      scenario.name.c_str(), shared.model.settle_s);
  std::printf("mu_static: %.3f\nmu_kinetic: %.3f\n", s.mu_static, s.mu_kinetic);
  std::printf("object_weight_N: %.1f\n", s.object_weight_N);
  std::printf("object_breakaway_force_N: %.1f\n", s.breakaway_force_N);
  std::printf("object_sliding_force_N: %.1f\n", s.sliding_force_N);
  std::printf("robots_weight_N: %.1f\n", s.robots_weight_N);
  std::printf("feet_friction_N: %.1f\n", s.feet_friction_N);
  std::printf("lift_for_friction_N: %.1f\n", s.lift_for_friction_N);
  for (const hil::RobotStatics& r : s.robots) {
    const std::string k = r.name + "_";
    std::printf("%smass_kg: %.2f\n", k.c_str(), r.mass_kg);
    std::printf("%sdrive_sign_x: %+d\n", k.c_str(), r.drive_sign_x);
    std::printf("%scom_x_m: %.4f\n", k.c_str(), r.com_x_m);
    std::printf("%shand_x_m: %.4f\n", k.c_str(), r.hand_x_m);
    std::printf("%shand_height_m: %.4f\n", k.c_str(), r.hand_height_m);
    std::printf("%stip_edge_x_m: %.4f\n", k.c_str(), r.tip_edge_x_m);
    std::printf("%scom_lever_m: %.4f\n", k.c_str(), r.com_lever_m);
    std::printf("%shand_lever_m: %.4f\n", k.c_str(), r.hand_lever_m);
    std::printf("%stipping_force_N: %.1f\n", k.c_str(), r.tipping_force_N);
    std::printf("%shand_moment_to_stand_Nm: %.1f\n", k.c_str(), r.hand_moment_to_stand_Nm);
  }
  std::printf("tipping_force_N: %.1f\n", s.tipping_force_N);
  std::printf("lift_to_stand_N: %.1f\n", s.lift_to_stand_N);
  std::printf("max_object_mass_feet_hold_kg: %.1f\n", s.max_object_mass_feet_hold_kg);
  std::printf("max_object_mass_to_stand_kg: %.1f\n", s.max_object_mass_to_stand_kg);
  std::printf("feet_hold: %s\n", yes_no(s.feet_hold));
  std::printf("robots_stand: %s\n", yes_no(s.robots_stand));
  // The verdicts are the load's warnings (moth run and check-config print the same).
  const std::vector<hil::ScenarioWarning> verdicts = hil::statics_warnings(s);
  for (const hil::ScenarioWarning& w : verdicts) {
    std::printf("verdict [%s]: %s\n", w.key.c_str(), w.message.c_str());
  }
  if (verdicts.empty()) std::printf("verdict: the robots can start the object standing\n");
  return 0;
}

}  // namespace

void add_statics_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "statics", "whether a push/pull scenario can start its object with the feet flat");
  auto path = std::make_shared<std::string>();
  cmd->add_option("scenario", *path, "scenario file (kind push_pull)")->required();
  cmd->callback(
      [path] { run_reporting_errors("statics", [path] { return print_statics(*path); }); });
}

}  // namespace moth::cli
