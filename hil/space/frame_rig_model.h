#pragma once
// What a frame-based rig back-end (and `moth devsim`, its emulated rig on SocketCAN) needs to
// know: the rig's CAN layout (drivers/rig, from the rig file), the drives' scalings and checks,
// the HEXA's geometry, the F/T layout and the arm profile; for the emulated rig also plant/rig's
// models. The defaults are the shipped rig's (hil/space/README.md, "Frame-based back-ends").
#include <string>

#include "drivers/axis/csp_axis.h"
#include "drivers/ft/ft_layout.h"
#include "drivers/hexa/hexa_geometry.h"
#include "drivers/hexa_table/hexa_table.h"
#include "drivers/rig/rig_devices.h"
#include "drivers/rig/rig_layout.h"
#include "drivers/slave_arm/arm_profile.h"
#include "drivers/xy_table/xy_table.h"
#include "plant/devices/rig_emulator.h"
#include "plant/rig/slave_rig.h"
#include "plant/rig/table_servo.h"

namespace moth::hil {

// The shipped full rig's layout (config/rig/space-rig.yaml): X-Y on bus xy, the HEXA's cranks
// 1-6 two by two on hexa-a..c, the F/T sensor and the slave arm (CAN FD) on slave.
[[nodiscard]] drivers::rig::RigLayout default_space_rig_layout();

struct FrameRigModel {
  drivers::rig::RigLayout layout = default_space_rig_layout();  // or the named rig file's
  // The drives' scalings and checks, the HEXA geometry, the F/T layout and the arm profile: the
  // rig file's `devices:` parameters (the ids come from the layout).
  drivers::rig::RigDevices devices;
  // Stepped mode over SocketCAN: the longest wait for a SYNC's answers (a timeout is a fault).
  double answer_timeout_s = 0.1;
  // The tables' limits (both back-ends) and plant/rig's models (the emulated rig).
  plant::TableServoModel tables;
  plant::SlaveRigModel slave_rig;
};

// The host drivers' models from a FrameRigModel (throws std::invalid_argument naming what is
// missing or wrong in the layout).
[[nodiscard]] drivers::XyTableModel xy_table_model(const FrameRigModel& model, double period_s);
[[nodiscard]] drivers::HexaTableModel hexa_table_model(const FrameRigModel& model, double period_s);
// The emulated rig's model: the same nodes, scalings and models (with_slave_arm: the F/T
// sensor and the arm are on the buses).
[[nodiscard]] plant::RigEmulatorModel rig_emulator_model(const FrameRigModel& model,
                                                         bool with_slave_arm);
// The nodes whose device name starts with `prefix` ("xy_table.", "hexa_table."), in layout order.
[[nodiscard]] std::vector<const drivers::rig::NodeSpec*> nodes_of(
    const drivers::rig::RigLayout& layout, const std::string& prefix);

}  // namespace moth::hil
