#pragma once
// The device parameters of a rig, beside its CAN layout (rig_layout.h): the drives' scalings
// and checks, the HEXA's geometry, the F/T sensor's frame layout and the slave arm's profile.
// Read from the rig file's `devices:` entries (hil/config/rig_layout_reader.h); the defaults
// are the shipped rig's, and drivers/README.md says where each comes from.
#include <numbers>

#include "drivers/ft/ft_layout.h"
#include "drivers/hexa/hexa_geometry.h"
#include "drivers/slave_arm/arm_profile.h"

namespace moth::drivers::rig {

struct RigDevices {
  // X-Y drives: a 0.1 um linear encoder; |target two cycles ago - actual| beyond the limit is a
  // following error.
  double xy_counts_per_m = 1e7;
  double xy_max_following_error_m = 0.02;
  // HEXA cranks: a 23-bit absolute encoder per turn; 20 rad/s at 1 kHz.
  double hexa_counts_per_rad = 8388608.0 / (2.0 * std::numbers::pi);
  double hexa_max_following_error_rad = 0.2;
  double hexa_max_step_rad = 0.02;  // per cycle: the cranks' speed limit
  SymmetricHexaParams hexa_geometry_params;
  HexaGeometry hexa_geometry = make_symmetric_hexa_geometry(hexa_geometry_params);
  // The frame ids and the node id come from the layout's nodes, the rest from here.
  ft::FtLayout ft_layout;
  slave_arm::ArmProfile arm_profile;
};

}  // namespace moth::drivers::rig
