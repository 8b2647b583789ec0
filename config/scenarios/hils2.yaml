# HILS 2, thesis §2.5.4-2.5.5 (Fig. 2.14-2.17): the default main job.
#   moth run config/scenarios/hils2.yaml --clock stepped --out DIR
# A 4500 kg payload (Table 2.3) is transferred along x by teleoperation with a 5 s communication
# delay each way. The operator (scripted below, shaped like Fig. 2.15: a quick push, then a
# hand's uneven hold around 0.015-0.02 m/s, then a release) commands on earth; the slave sees
# f_m and x_vir 5 s later. Thesis: the human's v_s,r exceeds HILS 1's 0.01 m/s, so the peak
# force is larger, about 28 N (max_force_N); the virtual arm, shifted 5 s later, predicts the
# slave within 0.002 m (max_position_error_m <= 2 mm, compared on orbit with x_vir(t - 5 s)).
# y and z inputs are zero (§2.5.1).
name: hils2
kind: space_hil
description: 4500 kg payload teleoperated with a 5 s delay; virtual arm vs slave arm (thesis 2.5.4-2.5.5)
duration_s: 40
executive:
  period_s: 0.001
  clock: stepped
payload: {file: ../payloads/payload-4500kg.yaml}
tables: {file: ../rig/tables.yaml}
compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}
slave_rig: {file: ../rig/slave-rig.yaml}
# Gains: Table 2.2 (K_c is Table 2.2's K_v; the file says why). 5 s each way (5000 samples).
teleop: {file: ../teleop/thesis-table-2.2.yaml, force_feedback: true, delay_s: 5.0}
operator:
  # [t_s, f_x_N] on earth; v_s,r = K_s G f_m = f_m / 140 m/s (3.0 N -> 0.0214 m/s).
  master_force_N:
    - [0.0, 0.0]
    - [2.0, 0.0]
    - [2.4, 3.0]     # the push
    - [4.0, 2.7]
    - [7.0, 2.3]
    - [10.0, 2.8]
    - [13.0, 2.1]
    - [16.0, 2.5]
    - [18.0, 2.4]
    - [19.0, 0.0]    # the release
rig: {file: ../rig/space-rig.yaml}   # the CAN layout; back-end simulated (default) or can (--can)
