# HILS 1 with a 6000 kg payload (§2.5.1: 'two similar HILSs were carried out with virtual payloads of 3,000 kg and 6,000 kg'), thesis §2.5.2-2.5.3 (Fig. 2.12, 2.13).
#   moth run config/scenarios/hils1-6000kg.yaml --clock stepped --out DIR
# The slave arm transfers the payload along x at a constant 0.01 m/s for 20 s, then stops; no
# communication delay. The virtual arm on earth must predict the slave arm: max_position_error_m
# = max |x_vir - x_s| <= HILS 2's error <= 2 mm (§2.5.5); mean_force_error_N = mean |f_s - f_vir| (the thesis: the simple
# spring-damper model reproduces the mean force, not its oscillation).
name: hils1-6000kg
kind: space_hil
description: 6000 kg payload at 0.01 m/s for 20 s, no delay; virtual arm vs slave arm (thesis 2.5.2-2.5.3)
duration_s: 30
executive:
  period_s: 0.001
  clock: stepped
payload: {file: ../payloads/payload-6000kg.yaml}
tables: {file: ../rig/tables.yaml}
compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}
slave_rig: {file: ../rig/slave-rig.yaml}
# Gains: Table 2.2 (K_c is Table 2.2's K_v; the file says why).
teleop: {file: ../teleop/thesis-table-2.2.yaml, force_feedback: true, delay_s: 0}
operator:
  master_force_N:          # [t_s, f_x_N]: 1.4 N (0.01 m/s) from 1 s to 21 s
    - [0.0, 0.0]
    - [1.0, 0.0]
    - [1.0, 1.4]
    - [21.0, 1.4]
    - [21.0, 0.0]
rig: {file: ../rig/space-rig.yaml}   # the CAN layout; back-end simulated (default) or can (--can)
