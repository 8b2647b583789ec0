# What moth publishes over DDS, from the row of named signals every scenario logs (log.csv's
# columns). One entry per topic; a topic is published when every signal it names is in the
# run's row, and skipped otherwise (so one table serves every scenario; `moth run` lists the
# skipped ones). To publish a new scenario's signals, add entries here (or pass your own file
# with `moth run --dds-topics FILE`); no code changes. Format: hil/dds/README.md.
#
#   name:     the ROS 2 topic (DDS topic rt/<name without the leading />)
#   type:     geometry_msgs/WrenchStamped  fields force, torque      {x, y, z}
#             geometry_msgs/TwistStamped   fields linear, angular    {x, y, z}
#             geometry_msgs/PoseStamped    fields position {x, y, z}, rpy {roll, pitch, yaw}
#                                          (R = Rz(yaw) Ry(pitch) Rx(roll), sent as a quaternion)
#             sensor_msgs/JointState       joints: [{name, position, velocity, effort}, ...]
#   a field's axis: a signal name, or a number (a constant); an axis left out is 0.
#   rate_hz:  at most the cycle rate (default: the cycle rate); every n-th row is sent,
#             n = round(cycle rate / rate_hz).
#   frame_id: header.frame_id (default "world").
# header.stamp is the executive's cycle time of the row.
topics:
  # The space HIL (kind space_hil), thesis Fig. 2.5.
  - name: /moth/hil/wrench            # f_s: the F/T reading in the world frame
    type: geometry_msgs/WrenchStamped
    frame_id: world
    force: {x: f_s_x_N, y: f_s_y_N, z: f_s_z_N}
    torque: {x: f_s_tx_Nm, y: f_s_ty_Nm, z: f_s_tz_Nm}
  - name: /moth/virtual/wrench        # f_vir: the virtual contact force on earth
    type: geometry_msgs/WrenchStamped
    force: {x: f_vir_x_N, y: f_vir_y_N, z: f_vir_z_N}
  - name: /moth/operator/master_force # f_m as the cycle used it (the input is /moth/operator/wrench)
    type: geometry_msgs/WrenchStamped
    force: {x: f_m_x_N, y: f_m_y_N, z: f_m_z_N}
  - name: /moth/payload/pose          # the HIL payload (its centre of mass)
    type: geometry_msgs/PoseStamped
    position: {x: payload_x_m, y: payload_y_m, z: payload_z_m}
    rpy: {roll: payload_roll_rad, pitch: payload_pitch_rad, yaw: payload_yaw_rad}
  - name: /moth/payload/twist
    type: geometry_msgs/TwistStamped
    linear: {x: payload_v_x_mps, y: payload_v_y_mps, z: payload_v_z_mps}
  - name: /moth/slave/pose            # x_s: the slave arm's hand
    type: geometry_msgs/PoseStamped
    position: {x: x_s_x_m, y: x_s_y_m, z: x_s_z_m}
    rpy: {roll: x_s_roll_rad, pitch: x_s_pitch_rad, yaw: x_s_yaw_rad}
  - name: /moth/slave/twist
    type: geometry_msgs/TwistStamped
    linear: {x: v_s_x_mps, y: v_s_y_mps, z: v_s_z_mps}
  - name: /moth/virtual/pose          # x_vir: the virtual arm on earth
    type: geometry_msgs/PoseStamped
    rate_hz: 100
    position: {x: x_vir_x_m, y: x_vir_y_m, z: x_vir_z_m}
  - name: /moth/virtual/twist
    type: geometry_msgs/TwistStamped
    rate_hz: 100
    linear: {x: v_vir_x_mps, y: v_vir_y_mps, z: v_vir_z_mps}
  - name: /moth/table/joint_states    # the HEXA + X-Y table axes, measured
    type: sensor_msgs/JointState
    rate_hz: 100
    joints:
      - {name: x, position: table_x_m}
      - {name: y, position: table_y_m}
      - {name: z, position: table_z_m}
      - {name: roll, position: table_roll_rad}
      - {name: pitch, position: table_pitch_rad}
      - {name: yaw, position: table_yaw_rad}
  - name: /moth/table/command         # what the tables are commanded (after compensation)
    type: sensor_msgs/JointState
    rate_hz: 100
    joints:
      - {name: x, position: table_cmd_x_m}
      - {name: y, position: table_cmd_y_m}
      - {name: z, position: table_cmd_z_m}
      - {name: roll, position: table_cmd_roll_rad}
      - {name: pitch, position: table_cmd_pitch_rad}
      - {name: yaw, position: table_cmd_yaw_rad}
  # What the operator's display shows on earth: the slave as the downlink delivers it, t_delay
  # late (moth operator's readout).
  - name: /moth/earth/slave/pose
    type: geometry_msgs/PoseStamped
    rate_hz: 100
    position: {x: x_s_on_earth_x_m}
  - name: /moth/earth/slave/wrench
    type: geometry_msgs/WrenchStamped
    rate_hz: 100
    force: {x: f_s_on_earth_x_N}
  # The demo scenario (kind demo): a mass on a spring, one axis.
  - name: /moth/demo/state
    type: sensor_msgs/JointState
    joints:
      - {name: mass, position: x_m, velocity: v_mps, effort: force_N}

# The executive's own topics (not from the row): moth_msgs/ExecutiveState on
# /moth/executive/state (on change), moth_msgs/CycleStats on /moth/executive/cycle_stats and
# diagnostic_msgs/DiagnosticArray on /moth/diagnostics, at these rates of executive time.
status:
  cycle_stats_hz: 10
  diagnostics_hz: 1

# The operator's master force f_m, for scenarios with `operator: {source: dds}`.
operator:
  name: /moth/operator/wrench        # geometry_msgs/WrenchStamped, force [N] and torque [Nm]
  max_force_N: 100                   # |force| above this: rejected
  max_torque_Nm: 20                  # |torque| above this: rejected
  stale_timeout_s: 0.5               # no accepted sample for this long: f_m is set to zero
