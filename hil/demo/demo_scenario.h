#pragma once
// The demo scenario kind: a mass on a PD servo tracking a sine, a configurable compute load and
// an optional injected fault. It needs no hardware and exercises every part of the executive:
// ordered tasks sharing state, signals, metrics, the safe stop, and faults.
//
//   kind: demo
//   plant:      {mass_kg: 2.0, damping_Ns_per_m: 0.5}
//   controller: {kp_N_per_m: 400, kd_Ns_per_m: 40}
//   reference:  {amplitude_m: 0.1, frequency_hz: 0.5}
//   load:       {busy_us: 0}        # spin this long each cycle (timing benchmarks)
//   fault_at_s: 3.0                 # optional: the controller faults here, the run safe-stops
#include "hil/scenario/scenario.h"

namespace moth::hil {

void build_demo_scenario(config::Map& root, const config::Document& doc, Scenario& out);

}  // namespace moth::hil
