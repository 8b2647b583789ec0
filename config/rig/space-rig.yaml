# The space HIL rig as CAN sees it: which device sits on which bus, with which node id. The
# layout and why: drivers/README.md ("CAN layout and bus-load budget"). `moth busload` prints
# every bus's frames and worst-case load; `moth check-config` refuses a bus over budget_percent.
name: space-rig
rate_hz: 1000              # one SYNC per executive cycle
budget_percent: 60         # worst-case load a bus may carry: room for retransmissions and EMCY
heartbeat_period_ms: 100   # producer time moth sets on every CANopen node (0x1017)
# In this order `--can IF[,IF...]` maps the buses to interfaces (can0..can4 on the rig).
buses:
  - {name: xy, bitrate_bps: 1000000}       # the X-Y table's two drives
  - {name: hexa-a, bitrate_bps: 1000000}   # HEXA crank drives 1-2
  - {name: hexa-b, bitrate_bps: 1000000}   # 3-4
  - {name: hexa-c, bitrate_bps: 1000000}   # 5-6
  # The slave side: the F/T sensor's classical frames and the arm's CAN FD PDOs, 5 Mbit/s data
  # phase with bit-rate switch.
  - {name: slave, bitrate_bps: 1000000, data_bitrate_bps: 5000000}
devices:
  xy_table:
    axes:
      - {name: x, bus: xy, node_id: 1}
      - {name: y, bus: xy, node_id: 2}
    counts_per_m: 1.0e7              # a 0.1 um linear encoder
    max_following_error_m: 0.02      # |target two cycles ago - actual|
  # The HEXA's node ids are unique across its buses, so that one id names one crank.
  hexa_table:
    axes:
      - {name: arm1, bus: hexa-a, node_id: 1}
      - {name: arm2, bus: hexa-a, node_id: 2}
      - {name: arm3, bus: hexa-b, node_id: 3}
      - {name: arm4, bus: hexa-b, node_id: 4}
      - {name: arm5, bus: hexa-c, node_id: 5}
      - {name: arm6, bus: hexa-c, node_id: 6}
    counts_per_rad: 1335088.428860218  # 2^23 counts per turn (a 23-bit absolute encoder)
    max_following_error_rad: 0.2     # per crank
    max_step_rad: 0.02               # per cycle: 20 rad/s at 1 kHz, the cranks' speed limit
    # The 6-RSS mechanism (drivers/hexa/README.md): crank pivots in three pairs on the base
    # circle, rod joints in three pairs on the platform circle, 120 deg apart.
    geometry:
      base_radius_m: 0.25
      platform_radius_m: 0.15
      base_half_spacing_deg: 10
      platform_half_spacing_deg: 50
      crank_length_m: 0.10
      rod_length_m: 0.35
      crank_limit_rad: 1.2            # travel about the horizontal crank, each way
  # 16 counts/N and 500 counts/Nm hold the sensor's 1980 N / 60 Nm range in int16 with headroom
  # (drivers/README.md, "Why these divisors").
  ft_sensor: {bus: slave, command_id: 0x064, sample_ids: [0x001, 0x002],
              counts_per_N: 16, counts_per_Nm: 500}
  # One count of each field of the arm's profile (drivers/README.md, "drivers/slave_arm").
  slave_arm: {bus: slave, node_id: 10, bit_rate_switch: true,
              linear_velocity_resolution_mps: 1.0e-7, angular_velocity_resolution_radps: 1.0e-6,
              position_resolution_m: 1.0e-8, angle_resolution_rad: 1.0e-8}
