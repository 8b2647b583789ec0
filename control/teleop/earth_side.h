#pragma once
// The earth side of one cycle (thesis Fig. 2.5, left half): the operator's master force drives
// the virtual arm (eq. 2.4-2.6), whose contact (eq. 2.7) drives the virtual payload (eq. 2.8-
// 2.10). Order within the cycle follows eq. 2.7's time arguments: the contact force at t uses the
// payload at t - dt, then the payload steps with it.
#include "control/teleop/virtual_arm.h"
#include "control/teleop/virtual_contact.h"
#include "control/teleop/virtual_payload.h"

namespace moth::control {

struct EarthSideModel {
  VirtualArmModel arm;
  VirtualContactModel contact;
  VirtualPayloadModel payload;
};

// Throws std::invalid_argument naming the field (see the blocks' validate()).
void validate(const EarthSideModel& model);

struct EarthSideData {
  VirtualArmData arm;
  VirtualPayloadState payload;
};

// Both at rest, the arm at `arm_pose` holding the payload's grip point at the same pose (the
// contact spring relaxed). RT-safe.
void reset(EarthSideData& data, const Pose6& arm_pose) noexcept;

// One cycle. False (a gimbal lock of the arm or the payload) leaves the data partly stepped; the
// caller treats it as a fault. RT-safe.
[[nodiscard]] bool step_earth_side(const EarthSideModel& model, EarthSideData& data,
                                   const Wrench6& master_force_N, double dt_s) noexcept;

}  // namespace moth::control
