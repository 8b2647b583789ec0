# The demo scenario: a 2 kg mass on a PD servo tracking a 0.1 m, 0.5 Hz sine. Needs no hardware.
#   moth run config/scenarios/demo.yaml --clock stepped
name: demo
kind: demo
description: PD-servoed mass tracking a sine; exercises the executive (tasks, signals, safe stop)
duration_s: 10
executive:
  period_s: 0.001
  clock: stepped
  overrun_policy: skip
  log_every_n_cycles: 1
  safe_stop_timeout_s: 2
  rt: {lock_memory: true, priority: 80, cpu: -1, hardware_cpu: -1, stack_prefault_kB: 512,
       heap_reserve_MB: 64}
plant: {mass_kg: 2.0, damping_Ns_per_m: 0.5}
controller: {kp_N_per_m: 400, kd_Ns_per_m: 40}
reference: {amplitude_m: 0.1, frequency_hz: 0.5}
load: {busy_us: 0}
