#include "control/rbd/center_of_mass.h"

#include "control/rbd/passes.h"

namespace moth::control::rbd {

void center_of_mass(const Model& model, Data& data, ConstVectorRef q) {
  detail::placements(model, data, q);
  detail::subtree_com_pass(model, data);
  data.com_W = data.subtree_h_W[0] / data.subtree_mass_kg[0];
}

void jacobian_center_of_mass(const Model& model, Data& data, ConstVectorRef q) {
  center_of_mass(model, data, q);
  detail::joint_jacobians_pass(model, data);
  const double total_kg = data.subtree_mass_kg[0];
  // A unit rate of the joint of body i moves its subtree rigidly with twist J_i (world, at the
  // origin): the subtree's centre of mass c_i moves at v_O + w x c_i.
  for (int i = 1; i < model.nbodies; ++i) {
    const std::size_t b = static_cast<std::size_t>(i);
    const int k = model.idx_v(i);
    const Vector3 c = data.subtree_h_W[b] / data.subtree_mass_kg[b];
    data.Jcom.col(k) = (data.subtree_mass_kg[b] / total_kg) *
                       (data.J.col(k).head<3>() + data.J.col(k).tail<3>().cross(c));
  }
  for (int k = 0; k < 6; ++k) {
    data.Jcom.col(k) = data.J.col(k).head<3>() + data.J.col(k).tail<3>().cross(data.com_W);
  }
}

}  // namespace moth::control::rbd
