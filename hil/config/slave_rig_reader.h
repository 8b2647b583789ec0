#pragma once
// slave_rig: the slave side of the rig, plant::SlaveRigModel.
//   slave_rig: {file: ../rig/slave-rig.yaml, slave_arm: {time_constant_s: 0.02}}
//   slave_arm: {time_constant_s: 0.01, max_speed: [6]}          # s; m/s x3, rad/s x3
//   grip:      {stiffness: [6], damping: [6]}                    # N/m, Nm/rad; Ns/m, Nms/rad
//   ft_sensor: {bias: [6], noise_std: [6], resolution: [6], range: [6], seed: 1}
// Starts from SlaveRigModel{}'s defaults; the file first, inline keys override it. Validated
// where read (the checks of plant::validate for the arm, the grip and the sensor).
#include "hil/config/reader.h"
#include "plant/rig/slave_rig.h"

namespace moth::hil::config {

plant::SlaveRigModel read_slave_rig(Map& map, const Document& doc);

}  // namespace moth::hil::config
