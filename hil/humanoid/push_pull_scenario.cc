// kind: push_pull — the thesis' humanoid push/pull simulations (§3.3, §4.3) as executive tasks.
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "control/rbd/urdf_loader.h"
#include "hil/humanoid/humanoid_scenarios.h"
#include "hil/humanoid/push_pull_statics.h"
#include "hil/humanoid/push_pull_tasks.h"

namespace moth::hil {

void build_push_pull_scenario(config::Map& root, const config::Document& doc, Scenario& out) {
  auto shared = std::make_shared<PushPullShared>();
  const double period_s = static_cast<double>(out.executive.period_ns) * 1e-9;
  shared->model = read_push_pull(root, doc, period_s);
  if (doc.has_errors()) return;  // load_scenario reports them all
  // The world and the generators are built here, not at configure, so `moth check-config`
  // finds what only the models can refuse (a frame, a pose whose soles cannot stand flat).
  try {
    shared->world = std::make_unique<plant::ode::PushPullWorld>(shared->model.world);
    for (std::size_t r = 0; r < shared->model.robots.size(); ++r) {
      shared->generators.push_back(control::humanoid::make_generator_model(
          control::rbd::load_urdf_file(shared->model.world.robots[r].urdf_path),
          shared->model.robots[r].generator));
    }
  } catch (const std::exception& e) {
    root.where("robots").error(std::string("cannot build the world or a generator: ") + e.what());
    return;
  }
  for (const auto& g : shared->generators) {
    shared->channels.push_back(std::make_unique<RobotChannel>(g));
  }
  // Settled here rather than at the first configure (settle_world runs once), so that the
  // statics can warn before the run, moth check-config included. Same thread, same steps.
  settle_world(*shared, period_s);
  shared->statics = push_pull_statics(*shared);
  for (ScenarioWarning& w : statics_warnings(shared->statics)) {
    out.warnings.push_back(std::move(w));
  }
  for (std::size_t r = 0; r < shared->generators.size(); ++r) {
    out.tasks.push_back(std::make_unique<GeneratorTask>(*shared, r));
  }
  out.tasks.push_back(std::make_unique<PlantTask>(*shared));
  out.tasks.push_back(std::make_unique<PushPullMetricsTask>(*shared));
  out.shared.push_back(shared);
}

}  // namespace moth::hil
