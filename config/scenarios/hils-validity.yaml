# HIL simulation validity, thesis §2.4.1 (Fig. 2.8, 2.9).
#   moth run config/scenarios/hils-validity.yaml --clock stepped --out DIR
# The slave arm holds the grip of a 3000 kg virtual payload (Table 2.1) and is given a step of
# the reference velocity v_s,r = 0.01 m/s along x (operator f_m = 1.4 N: K_s G f_m = 0.01 m/s).
# Accelerating the payload to 0.01 m/s takes m dv = 30 Ns (momentum_required_Ns); the impulse of
# the measured F/T force over the window (impulse_measured_Ns) must match it within 1 %. The
# thesis measured 28.43 Ns, integrating only until v_s "almost converged" 9.5 s after the step
# (impulse_to_settle_Ns is that figure here, to the 2 % settling time settle_time_s).
name: hils-validity
kind: space_hil
description: 3000 kg payload, step of v_s,r = 0.01 m/s; impulse of the F/T force vs m dv (thesis 2.4.1)
duration_s: 40
executive:
  period_s: 0.001
  clock: stepped
payload: {file: ../payloads/payload-3000kg.yaml}
tables: {file: ../rig/tables.yaml}
compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}
slave_rig: {file: ../rig/slave-rig.yaml}
# Gains: Table 2.2 (K_c is Table 2.2's K_v; the file says why). No communication delay.
teleop: {file: ../teleop/thesis-table-2.2.yaml, force_feedback: true, delay_s: 0}
operator:
  master_force_N:          # [t_s, f_x_N]: 0 until 1 s, then 1.4 N (a step)
    - [0.0, 0.0]
    - [1.0, 0.0]
    - [1.0, 1.4]
metrics:
  momentum_window_s: [1.0, 40.0]   # from the step to the end of the run
rig: {file: ../rig/space-rig.yaml}   # the CAN layout; back-end simulated (default) or can (--can)
