#pragma once
// Shared by the control/humanoid tests: the robots of config/robots, and the offline loop
// (control/humanoid/offline_loop.h) that closes a generator's loop without ODE.
#include <Eigen/Geometry>
#include <cstdio>
#include <string>

#include "control/humanoid/generator.h"
#include "control/humanoid/offline_loop.h"
#include "control/rbd/kinematics.h"
#include "control/rbd/urdf_loader.h"

namespace moth::control::humanoid::testing {

inline std::string robot_urdf(const std::string& name) {
  return std::string(MOTH_SOURCE_DIR) + "/config/robots/" + name + ".urdf";
}

inline GeneratorModel make_model(const std::string& robot, GeneratorConfig config) {
  return make_generator_model(rbd::load_urdf_file(robot_urdf(robot)), config);
}

inline std::string format(const Vector3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", v.x(), v.y(), v.z());
  return buf;
}

inline GeneratorConfig config_of(GeneratorKind kind) {
  GeneratorConfig c;
  c.kind = kind;
  return c;
}

inline void standing_state(const GeneratorModel& model, GeneratorIn& in) {
  standing_posture(model, in);
}
using KinematicPlant = humanoid::KinematicPlant;

}  // namespace moth::control::humanoid::testing
