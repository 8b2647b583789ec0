#include "control/rbd/energy.h"

#include "control/rbd/center_of_mass.h"
#include "control/rbd/kinematics.h"

namespace moth::control::rbd {

double kinetic_energy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  forward_kinematics(model, data, q, v);
  double energy_J = 0.0;
  for (int i = 0; i < model.nbodies; ++i) {
    const std::size_t b = static_cast<std::size_t>(i);
    energy_J += 0.5 * data.v[b].dot(model.inertia[b] * data.v[b]);
  }
  return energy_J;
}

double potential_energy(const Model& model, Data& data, ConstVectorRef q) {
  center_of_mass(model, data, q);
  return -model.mass_kg * model.gravity_W.dot(data.com_W);
}

Vector6 spatial_momentum_world(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  forward_kinematics(model, data, q, v);
  Vector6 h_W = Vector6::Zero();
  for (int i = 0; i < model.nbodies; ++i) {
    const std::size_t b = static_cast<std::size_t>(i);
    h_W += force_to_parent(data.oMi[b], model.inertia[b] * data.v[b]);
  }
  return h_W;
}

}  // namespace moth::control::rbd
