# Coefficient of restitution through the tables, with delay-time compensation.
#   moth run config/scenarios/cor-compensated.yaml --clock stepped --out DIR
# A 300 kg payload (the CoR check of control/dtc/README.md, "Table response delay and the CoR") is
# thrown at 0.05 m/s along x against an undamped spring of 3 Hz natural frequency. The spring pushes
# on the grip where the X-Y table actually is, so the force lags the payload by the table's response
# delay tau (7.57 ms with config/rig/tables.yaml): theory CoR = exp(pi*wn*tau/2) = 1.251 (metric
# cor_predicted); cor_ideal = 1 (no delay). Here the tables are commanded with the payload pose
# predicted over the identified delay (config/rig/table-delay.yaml, written by
# table-delay-calibration.yaml), integrating the payload's own dynamics: cor must be within 1 % of
# cor_ideal.
name: cor-compensated
kind: cor_collision
description: the same throw with the table command predicted over the identified delay
duration_s: 1.5
executive:
  period_s: 0.001
  clock: stepped
payload:
  mass_kg: 300            # the CoR check: m = 300 kg, 3 Hz contact (control/dtc/README.md)
  # Inertia: not used by a straight throw; scaled from thesis Table 2.1 (I/m = 0.01494 m^2).
  inertia_kgm2: [4.482, 4.560, 4.566]
tables: {file: ../rig/tables.yaml}
contact:
  axis: x
  natural_frequency_hz: 3.0   # k = m (2 pi 3)^2 = 106.6 kN/m
  gap_m: 0.01                 # 0.2 s of free flight first: the tables' start transient has died
throw_speed_mps: 0.05
compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}
