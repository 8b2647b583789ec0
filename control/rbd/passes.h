#pragma once
// The sweeps the public algorithms are made of (internal to control/rbd). Each works from
// placements already in data (detail::placements), so that a caller needing several results at
// one configuration (free_floating_dynamics) computes the placements once.
#include <vector>

#include "control/rbd/data.h"
#include "control/rbd/model.h"

namespace moth::control::rbd::detail {

// data.liMi, data.oMi, data.oMf from q.
void placements(const Model& model, Data& data, ConstVectorRef q);

// Body twists and spatial accelerations (body frames) for rates v and accelerations a (nullptr:
// zero); base_acceleration_offset is added to the base's (RNEA's -gravity; zero for
// kinematics).
void motion_pass(const Model& model, const std::vector<Transform>& liMi, ConstVectorRef v,
                 const double* a, const Vector6& base_acceleration_offset,
                 std::vector<Vector6>& v_out, std::vector<Vector6>& a_out);

// RNEA's backward sweep: body wrenches and the generalized forces (nv).
void force_pass(const Model& model, const std::vector<Transform>& liMi,
                const std::vector<Inertia>& inertias, const std::vector<Vector6>& v,
                const std::vector<Vector6>& a, std::vector<Vector6>& f,
                Eigen::Ref<Eigen::VectorXd> tau);

// data.Ycrb (world frame) and data.M for the given inertias (RBDA algorithm 6.2 in world
// coordinates); needs data.J (joint_jacobians_pass).
void crba_pass(const Model& model, Data& data, const std::vector<Inertia>& inertias);

// data.J from data.oMi.
void joint_jacobians_pass(const Model& model, Data& data);

// data.subtree_mass_kg and data.subtree_h_W (real links) from data.oMi.
void subtree_com_pass(const Model& model, Data& data);

// The world-aligned Jacobian of a frame from data.J and data.oMf: [p_dot; w] in world axes.
void frame_jacobian_world_aligned(const Model& model, const Data& data, int frame,
                                  Matrix6XRef J_out);

// The frame's classical acceleration, world axes: [R (a + w x v); R alpha] with (v, w) the
// frame twist and (a, alpha) its spatial acceleration, from the given body motion.
Vector6 frame_classical_acceleration_world(const Model& model, const Data& data,
                                           const std::vector<Vector6>& v,
                                           const std::vector<Vector6>& a, int frame);

}  // namespace moth::control::rbd::detail
