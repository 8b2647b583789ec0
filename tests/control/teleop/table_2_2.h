#pragma once
// Table 2.2's gains (x, y, z; the rotational entries are 0), G = 10, for the teleop tests.
#include "control/teleop/slave_arm_law.h"
#include "control/teleop/virtual_arm.h"

namespace moth::control::testing {

inline Vector6 xyz(double v) { return (Vector6() << v, v, v, 0.0, 0.0, 0.0).finished(); }

inline SlaveArmLawModel table_2_2_slave_law() {
  SlaveArmLawModel m;
  m.force_scale = Vector6::Constant(10.0);
  m.force_feedback_gain = xyz(1.0 / 1400.0);
  m.coupling_gain = xyz(80.0 / 1000.0);
  m.damping = xyz(0.3);
  return m;
}

inline VirtualArmModel table_2_2_virtual_arm() {
  VirtualArmModel m;
  m.force_scale = Vector6::Constant(10.0);
  m.force_feedback_gain = xyz(1.0 / 1400.0);
  m.damping = xyz(0.3);
  return m;
}

inline VirtualContactModel table_2_2_contact() {
  VirtualContactModel m;
  m.stiffness = xyz(746000.0);
  m.damping = xyz(1000.0);
  return m;
}

}  // namespace moth::control::testing
