# Response delay of the tables, identified by the table-delay calibration
# (kind table_calibration; see plant/rig/README.md). Written by the calibration run,
# read by the HIL scenarios through compensation.delay_from. Low-frequency delay:
# transport + lag (s). xy: the X-Y table (x, y); hexa: the HEXA (z, roll, pitch, yaw).
xy_delay_s: 0.00757218091427
hexa_delay_s: 0.00300041606391
identified_by: "config/scenarios/table-delay-calibration.yaml"
xy_fit_percent: 99.9240934725
hexa_fit_percent: 99.9241601815
# The rig it was identified on (a run on another rig is warned: hil/space/README.md).
rig_backend: "simulated"
rig_hash: "d595b684795b9a3a"
rig:
  - "period_s=0.001"
  - "latency_cycles=2"
  - "layout.name=space-rig"
  - "layout.rate_hz=1000"
  - "bus.xy.bitrate=1000000"
  - "bus.hexa-a.bitrate=1000000"
  - "bus.hexa-b.bitrate=1000000"
  - "bus.hexa-c.bitrate=1000000"
  - "bus.slave.bitrate=1000000/5000000"
  - "node.xy_table.x=xy:1"
  - "node.xy_table.y=xy:2"
  - "node.hexa_table.arm1=hexa-a:1"
  - "node.hexa_table.arm2=hexa-a:2"
  - "node.hexa_table.arm3=hexa-b:3"
  - "node.hexa_table.arm4=hexa-b:4"
  - "node.hexa_table.arm5=hexa-c:5"
  - "node.hexa_table.arm6=hexa-c:6"
  - "node.ft_sensor=slave:0"
  - "node.slave_arm=slave:10"
  - "drives.xy_counts_per_m=10000000"
  - "drives.hexa_counts_per_rad=1335088.43"
  - "hexa.geometry_fnv=db98515bb518bb50"
  - "tables.xy_response.dynamics=second_order"
  - "tables.xy_response.transport_delay_s=0"
  - "tables.xy_response.natural_frequency_hz=40"
  - "tables.xy_response.damping_ratio=0.7"
  - "tables.hexa_response.dynamics=first_order"
  - "tables.hexa_response.transport_delay_s=0"
  - "tables.hexa_response.time_constant_s=0.001"
