# One humanoid pulls a 25 kg box (thesis "Massive object transportation by humanoid robots",
# §3.3.3): HRP-2 on the -x side, its QP with the chapter 3 virtual masses (feet 1000 kg,
# hands 500 kg), mu 0.8 / 0.6 on feet and box; the hand reference p_r = FK(phi_ref) + [-0.045, 0, 0.006]
# (the chapter's p_hand,x - 0.045 m and p_hand,z + 0.006 m against the box's tilt).
#   moth run config/scenarios/pull-1robot.yaml --clock stepped --out /tmp/pull
name: pull-1robot
kind: push_pull
description: one HRP-2 pulls a 25 kg box, QP (thesis 3.3.3)
duration_s: 5
executive:
  period_s: 0.001
  clock: stepped
  safe_stop_timeout_s: 1
world:
  settle_s: 0.3
  # A contact slides (mu_k, friction along the slip only) above 10 mm/s, not the plant's default
  # 1 mm/s: QuickStep's unconverged contact velocities (a few mm/s at 50 iterations) otherwise
  # switch standing feet to sliding and they creep inside the cone (plant/ode/README.md).
  friction: {mu_static: 0.8, mu_kinetic: 0.6, slip_speed_threshold_mps: 0.01}
  stepper: {kind: quick, quick_iterations: 50}
object: {size_m: [1.8, 0.8, 1.0], mass_kg: 25}
robots:
  - name: pull
    urdf: ../robots/hrp2.urdf
    side: minus_x
    posture: {hip_pitch_rad: -0.3, knee_rad: 0.6, ankle_pitch_rad: -0.3, shoulder_pitch_rad: -0.9,
              elbow_rad: -0.6}
    servo:
      default_gain_Nm_per_rad: 3000
      damping_Nms_per_rad: 10
      groups:
        - {joint: shoulder, gain_Nm_per_rad: 1000, damping_Nms_per_rad: 3}
        - {joint: elbow, gain_Nm_per_rad: 500, damping_Nms_per_rad: 2}
        - {joint: wrist, gain_Nm_per_rad: 100, damping_Nms_per_rad: 0.3}
        - {joint: gripper, gain_Nm_per_rad: 20, damping_Nms_per_rad: 0.03}
        - {joint: neck, gain_Nm_per_rad: 100, damping_Nms_per_rad: 0.5}
    generator:
      kind: qp
      hand_virtual_mass_kg: 500
      foot_virtual_mass_kg: 1000
      hand_ref_offset_m: [-0.045, 0, 0.006]
