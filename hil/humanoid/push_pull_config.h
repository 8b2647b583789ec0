#pragma once
// The push/pull scenarios' model (thesis "Massive object transportation by humanoid robots",
// §3.3 and §4.3), read from YAML: the ODE world (floor, box, friction, stepper), one or two
// robots with their placement, servo gains and motion generator, and the settling phase.
// Configure time only.
#include <string>
#include <vector>

#include "control/humanoid/generator_model.h"
#include "hil/config/reader.h"
#include "plant/ode/push_pull_model.h"

namespace moth::hil {

enum class PushPullRole : std::uint8_t { kPush, kPull };
const char* role_name(PushPullRole role);

struct PushPullRobotConfig {
  std::string name;  // "push", "pull": the signal prefix
  PushPullRole role{PushPullRole::kPush};
  control::humanoid::GeneratorConfig generator;
  // Joint velocity the generator is given: the measured one, or its own reference velocity
  // (the integrated phi_dot_ref of the previous cycle). README.md, "Velocity".
  bool velocity_from_reference{false};
};

struct PushPullScenarioModel {
  plant::ode::PushPullWorldModel world;  // robots placed, handles at the hands
  std::vector<PushPullRobotConfig> robots;
  // Before the first cycle the world is stepped with phi_ref = q0 for settle_s (the robots
  // settle on their soles and the welds take the load; ODE sizes its arenas then).
  double settle_s{0.3};
};

// Reads `world`, `object` and `robots` from the scenario's root. Errors go to the document
// (file:line:col: key: expected ...); the robot files are loaded to place the robots, and a
// file that cannot be loaded is reported at its `urdf` key.
PushPullScenarioModel read_push_pull(config::Map& root, const config::Document& doc,
                                     double period_s);

}  // namespace moth::hil
