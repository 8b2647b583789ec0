#pragma once
// Inverse dynamics (RNEA), the joint-space inertia matrix (CRBA) and forward dynamics of the
// floating-base tree, Featherstone RBDA ch. 5-6, in body coordinates. Real links only (virtual
// masses enter through free_floating.h), gravity model.gravity_W. The generalized forces are
// tau = [wrench on the base, base axes, [f; n]; joint torques / forces], so that
// M(q) a + h(q, v) = tau. RT-safe: no allocation.
#include "control/rbd/data.h"
#include "control/rbd/model.h"

namespace moth::control::rbd {

// Which inertias an algorithm uses.
enum class Inertias : std::uint8_t { kReal, kWithVirtualMasses };

// tau(q, v, a) -> data.tau. Also leaves placements, data.v, data.a_gf, data.f.
void rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a);

// h(q, v) = rnea(q, v, 0) -> data.nle.
void nonlinear_effects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

// g(q) = rnea(q, 0, 0) -> data.g.
void gravity_vector(const Model& model, Data& data, ConstVectorRef q);

// M(q) -> data.M (both triangles). Also leaves placements, data.J and data.Ycrb (composite
// inertias, world frame).
void crba(const Model& model, Data& data, ConstVectorRef q, Inertias inertias = Inertias::kReal);

// a = M^-1 (tau - h) -> data.ddq, for cross-checks and simulation (a free-floating robot has a
// zero base wrench in tau). Leaves data.M, data.J, data.nle and data.M_llt.
[[nodiscard]] Status forward_dynamics(const Model& model, Data& data, ConstVectorRef q,
                                      ConstVectorRef v, ConstVectorRef tau);

}  // namespace moth::control::rbd
