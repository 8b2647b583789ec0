# Force feedback on, thesis §2.4.2: with force feedback (Fig. 2.11): thesis max 18 N, MSE 5.41 N^2.
#   moth run config/scenarios/ff-on.yaml --clock stepped --out DIR
# The slave arm pulls a 500 kg payload (Table 2.1) along x at 0.01 m/s for 60 s, then stops.
# Metrics: max_force_N (max |f_s|) and force_mse_N2 (eq. 2.11, over the whole run); both must be
# lower with force feedback (ff-on.yaml) than without (ff-off.yaml). "Without force feedback"
# drops the -K_s f_s term of eq. 2.2 (and of eq. 2.5, so the virtual arm still predicts the
# slave); the reference K_s G f_m keeps its scale.
name: ff-on
kind: space_hil
description: 500 kg payload pulled at 0.01 m/s for 60 s, force feedback on (thesis 2.4.2)
duration_s: 70
executive:
  period_s: 0.001
  clock: stepped
payload: {file: ../payloads/payload-500kg.yaml}
tables: {file: ../rig/tables.yaml}
compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}
slave_rig: {file: ../rig/slave-rig.yaml}
# Gains: Table 2.2 (K_c is Table 2.2's K_v; the file says why). No communication delay.
teleop: {file: ../teleop/thesis-table-2.2.yaml, force_feedback: true, delay_s: 0}
operator:
  master_force_N:          # [t_s, f_x_N]: 1.4 N (0.01 m/s) from 1 s to 61 s
    - [0.0, 0.0]
    - [1.0, 0.0]
    - [1.0, 1.4]
    - [61.0, 1.4]
    - [61.0, 0.0]
rig: {file: ../rig/space-rig.yaml}   # the CAN layout; back-end simulated (default) or can (--can)
