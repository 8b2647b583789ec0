#pragma once
// Closing a generator's loop without physics, for QP dumps, benchmarks and tests: a standing
// posture with the hands reaching forward, and a kinematic plant (perfect servos: phi follows
// phi_ref; the support sole stays where it stands, the base moves with it). No contact forces:
// the measured wrenches stay what the caller puts in GeneratorIn.
#include "control/humanoid/generator.h"
#include "control/rbd/data.h"

namespace moth::control::humanoid {

// Knees bent (hip -0.35, knee 0.70, ankle -0.35 rad keeps the soles flat), arms reaching forward
// (shoulder pitch -0.55, elbow -1.0 rad), both soles on z = 0, at rest; p_r = the hands' poses.
void standing_posture(const GeneratorModel& model, GeneratorIn& in);

class KinematicPlant {
 public:
  explicit KinematicPlant(const GeneratorModel& model) : data_(model.robot) {}
  // in.q, in.v <- the generator's reference, with the base placed so the support sole keeps its
  // world placement. Not RT-checked, but allocation-free.
  void step(const GeneratorModel& model, const GeneratorOut& out, GeneratorIn& in);

 private:
  rbd::Data data_;
};

}  // namespace moth::control::humanoid
