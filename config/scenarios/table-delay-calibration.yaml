# Identification of the tables' response delay (issue 3, "Delay-time compensation").
#   moth run config/scenarios/table-delay-calibration.yaml --clock stepped --out DIR
# A tapered linear chirp (0.2 -> 8 Hz, 2 mm) drives the X-Y table's x axis, then the HEXA's z
# axis; commanded vs measured actual is fitted by least squares (an ARX model over candidate
# transport delays; control/dtc/delay_identification.h). Metrics: identified_delay_s (X-Y
# table) and identified_hexa_delay_s, next to the plant's true values and the error in %.
# The result is written to config/rig/table-delay.yaml, which the HIL scenarios read through
# `compensation: {mode: predict, delay_from: ../rig/table-delay.yaml}`.
name: table-delay-calibration
kind: table_calibration
description: chirp excitation of the X-Y and HEXA tables, least-squares fit of their response delay
duration_s: 43            # 3 settles of 1 s + 2 sweeps of 20 s
executive:
  period_s: 0.001
  clock: stepped
  log_every_n_cycles: 1
tables: {file: ../rig/tables.yaml}
excitation:
  amplitude_m: 0.002      # peak chirp speed 2 mm * 2 pi * 8 Hz = 0.10 m/s, inside both limits
  f_start_hz: 0.2
  f_end_hz: 8.0           # well below the X-Y table's 40 Hz: the fit sees the low-order lag
  sweep_s: 20
  settle_s: 1
measurement_noise_m: 1.0e-6   # encoder-class noise on the recorded actual pose (seeded)
seed: 1
fit:
  max_delay_ms: 60        # transport delays scanned 0..60 ms
  denominator_order: 2    # covers first- and second-order servo lags
  numerator_taps: 3       # absorbs the fractional part of the delay
write_delay_to: ../rig/table-delay.yaml
rig: {file: ../rig/space-rig.yaml}   # the CAN layout; back-end simulated (default) or can (--can)
