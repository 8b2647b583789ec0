#include "control/humanoid/offline_loop.h"

#include <Eigen/Geometry>
#include <string>

#include "control/rbd/kinematics.h"

namespace moth::control::humanoid {
namespace {
inline std::size_t u(int i) { return static_cast<std::size_t>(i); }
}  // namespace

void standing_posture(const GeneratorModel& model, GeneratorIn& in) {
  const rbd::Model& r = model.robot;
  in.q.setZero();
  in.q[6] = 1.0;
  in.v.setZero();
  auto set = [&](const std::string& name, double value) {
    const int j = rbd::joint_index(r, name);
    if (j >= 0) in.q[7 + j] = value;
  };
  for (const std::string s : {"l_", "r_"}) {
    set(s + "hip_pitch", -0.35);
    set(s + "knee", 0.70);
    set(s + "ankle_pitch", -0.35);
    set(s + "shoulder_pitch", -0.55);
    set(s + "elbow", -1.0);
    set(s + "wrist_pitch", 0.1);
  }
  set("l_shoulder_roll", 0.1);
  set("r_shoulder_roll", -0.1);
  rbd::Data d(r);
  rbd::forward_kinematics(r, d, in.q);
  in.q[2] = -d.oMf[u(model.sole_frame[u(model.support)])].p.z();
  rbd::forward_kinematics(r, d, in.q);
  for (int h = 0; h < 2; ++h) in.hand_ref_W[u(h)] = d.oMf[u(model.hand_frame[u(h)])];
}

void KinematicPlant::step(const GeneratorModel& model, const GeneratorOut& out, GeneratorIn& in) {
  const std::size_t sole = u(model.sole_frame[u(model.support)]);
  rbd::forward_kinematics(model.robot, data_, in.q);
  const rbd::Transform sole_W = data_.oMf[sole];
  in.q.tail(model.n) = out.phi_ref;
  in.v.tail(model.n) = out.phi_dot_ref;
  rbd::forward_kinematics(model.robot, data_, in.q);
  const rbd::Transform base_sole = rbd::compose(rbd::inverse(data_.oMi[0]), data_.oMf[sole]);
  const rbd::Transform base_W = rbd::compose(sole_W, rbd::inverse(base_sole));
  in.q.head<3>() = base_W.p;
  in.q.segment<4>(3) = Eigen::Quaterniond(base_W.R).normalized().coeffs();
}

}  // namespace moth::control::humanoid
