#pragma once
// Energy and momentum of the real links, for conservation checks and monitoring. RT-safe.
#include "control/rbd/data.h"
#include "control/rbd/model.h"

namespace moth::control::rbd {

// 1/2 sum_i v_i^T I_i v_i [J]. Leaves the placements and data.v.
[[nodiscard]] double kinetic_energy(const Model& model, Data& data, ConstVectorRef q,
                                    ConstVectorRef v);

// -m g . c [J], zero at a centre of mass at the world origin. Leaves data.com_W.
[[nodiscard]] double potential_energy(const Model& model, Data& data, ConstVectorRef q);

// The robot's momentum in world axes: [linear (kg m/s); angular about the world origin
// (kg m^2/s)]. Leaves the placements and data.v.
[[nodiscard]] Vector6 spatial_momentum_world(const Model& model, Data& data, ConstVectorRef q,
                                             ConstVectorRef v);

}  // namespace moth::control::rbd
