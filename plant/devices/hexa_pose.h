#pragma once
// The HEXA table's pose two ways: as TableServo and the rig interface carry it, [x y z roll
// pitch yaw] relative to the table's home on the X-Y carriage (m, rad), and as its kinematics
// (drivers/hexa) carry it, the platform pose in the base frame B. The offset is applied at the
// home pose: p = p_home + [x y z], R = R_home R(roll, pitch, yaw) (control/math/pose6.h's
// roll-pitch-yaw). The emulated rig and the host back-end both convert with these.
#include "control/math/vector6.h"
#include "drivers/hexa/hexa_geometry.h"

namespace moth::plant {

[[nodiscard]] drivers::HexaPose hexa_pose_of(const drivers::HexaGeometry& geometry,
                                             const control::Pose6& offset) noexcept;
[[nodiscard]] control::Pose6 hexa_offset_of(const drivers::HexaGeometry& geometry,
                                            const drivers::HexaPose& pose) noexcept;

}  // namespace moth::plant
