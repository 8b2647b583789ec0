# Response delay of the tables, identified by the table-delay calibration
# (kind table_calibration; see plant/rig/README.md). Written by the calibration run,
# read by the HIL scenarios through compensation.delay_from. Low-frequency delay:
# transport + lag (s). xy: the X-Y table (x, y); hexa: the HEXA (z, roll, pitch, yaw).
xy_delay_s: 0.0075721790538
hexa_delay_s: 0.00300041007624
identified_by: "config/scenarios/table-delay-calibration.yaml"
xy_fit_percent: 99.9241382372
hexa_fit_percent: 99.9241892827
