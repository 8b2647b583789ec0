#pragma once
// Forward kinematics, frame Jacobians and frame accelerations. RT-safe: no allocation.
//
// Frame quantities come in two expressions (ReferenceFrame):
//   kLocalWorldAligned: [velocity of the frame origin; angular velocity], world axes;
//   kLocal:             the same two vectors in the frame's own axes (the body twist).
// J̇·v is the acceleration at zero generalized acceleration, computed by
// forward_kinematics(q, v, 0). For the world-aligned Jacobian it is the *classical*
// acceleration of the frame origin: R (a + w x v), where a is the linear part of the spatial
// acceleration. The spatial linear part alone (frame_spatial_acceleration) is not the
// derivative of J v: they differ by w x v, the centripetal term. For the local Jacobian,
// d/dt(J v) is the spatial acceleration in frame axes.
#include <cstdint>

#include "control/rbd/data.h"
#include "control/rbd/model.h"

namespace moth::control::rbd {

enum class ReferenceFrame : std::uint8_t { kLocal, kLocalWorldAligned };

// Placements: data.liMi, data.oMi, data.oMf.
void forward_kinematics(const Model& model, Data& data, ConstVectorRef q);
// ... and body twists data.v.
void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);
// ... and body spatial accelerations data.a (kinematic: no gravity).
void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                        ConstVectorRef a);

// data.J (and the placements) at q.
void compute_joint_jacobians(const Model& model, Data& data, ConstVectorRef q);

// The 6 x nv Jacobian of a frame, from data.J and data.oMf (call compute_joint_jacobians
// first). Columns of joints that do not move the frame are zero.
void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame reference,
                    Matrix6XRef J_out);

// From data.v / data.a (call forward_kinematics with v, and a, first).
[[nodiscard]] Vector6 frame_velocity(const Model& model, const Data& data, int frame,
                                     ReferenceFrame reference);
// [a; alpha]: the spatial acceleration of the frame (body-fixed), in the chosen axes.
[[nodiscard]] Vector6 frame_spatial_acceleration(const Model& model, const Data& data, int frame,
                                                 ReferenceFrame reference);
// [a + w x v; alpha]: the acceleration of the frame origin, in the chosen axes.
[[nodiscard]] Vector6 frame_classical_acceleration(const Model& model, const Data& data, int frame,
                                                   ReferenceFrame reference);

}  // namespace moth::control::rbd
