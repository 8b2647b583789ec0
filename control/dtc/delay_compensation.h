#pragma once
// Delay-time compensation of the table response (thesis ref. [55], Osaki, Konno, Uchiyama 2010).
//
// The tables reproduce the payload's motion only after their response delay tau, so the F/T
// sensor measures the contact where the payload *was*; against a stiff contact that acts as a
// negative damping k*tau and injects energy (CoR ~ exp(pi*wn*tau/2) > 1). Mode "predict"
// commands the tables with the payload pose predicted tau ahead by integrating the payload's own
// dynamics (step_payload) forward with the current wrench held, so what the tables reach after
// tau is the payload's pose *now*; the residual is third order in tau.
//
// Mode "off" commands the current pose.
#include <cstdint>

#include "control/payload/payload_dynamics.h"

namespace moth::control {

struct DelayCompensationModel {
  bool enabled{};                   // false: mode off
  double delay_s{};                 // identified response delay of the x-y axes (the X-Y table)
  double hexa_delay_s{-1.0};        // z, roll, pitch, yaw (the HEXA); < 0: same as delay_s
  double prediction_step_s{0.001};  // step of the forward integration (the last one is shorter)
};

// Throws std::invalid_argument on a negative or non-finite delay (naming the field) or a
// non-positive prediction step, or a delay longer than 1 s (the prediction would be meaningless
// and the integration long on the RT path).
void validate(const DelayCompensationModel& model);

struct TableCommand {
  Pose6 pose{Pose6::Zero()};              // [p_WB; roll pitch yaw] to command to the tables
  PoseRate6 velocity{PoseRate6::Zero()};  // its time derivative ([v_W; rpy rates])
};

// The pose (and velocity) to command to the tables, given the payload model, its current state
// and the current wrench. Allocation-free.
void table_command(const DelayCompensationModel& model, const PayloadModel& payload,
                   const PayloadState& state, const Wrench& wrench, TableCommand& out) noexcept;

}  // namespace moth::control
