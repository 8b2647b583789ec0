#pragma once
// Operations on the configuration q = [p_WB (3); quat_WB (x, y, z, w); joint positions], which
// lives on SE(3) x R^n, not in a vector space (nq = nv + 1). RT-safe: no allocation.
#include "control/rbd/model.h"
#include "control/rbd/spatial.h"

namespace moth::control::rbd {

// Base at the world origin, identity orientation, joints at 0 (the URDF zero pose).
void neutral_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q);

// q_out = q (+) v dt: the base moves along the exponential of its body twist v_b dt (so a
// constant v is an exact screw motion), the joints by qd dt. q_out may alias q.
void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt_s,
               Eigen::Ref<Eigen::VectorXd> q_out);

// Rescales the base quaternion to unit length.
void normalize_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q);

// The exponential of a body twist [v; w] (linear first) as a transform (SE(3) exp).
[[nodiscard]] Transform exp_twist(const Vector6& twist);

}  // namespace moth::control::rbd
