#pragma once
// Centre of mass of the real links and its Jacobian. RT-safe: no allocation.
#include "control/rbd/data.h"
#include "control/rbd/model.h"

namespace moth::control::rbd {

// data.com_W (and the placements, data.subtree_mass_kg, data.subtree_h_W).
void center_of_mass(const Model& model, Data& data, ConstVectorRef q);

// data.com_W and data.Jcom (3 x nv, com velocity = Jcom v); also leaves data.J. Column k sums,
// over the bodies that rate k moves, their mass share times the velocity of their subtree's
// centre of mass, so each column costs one cross product.
void jacobian_center_of_mass(const Model& model, Data& data, ConstVectorRef q);

}  // namespace moth::control::rbd
