# Two humanoids transport a 200 kg box (thesis "Massive object transportation by humanoid
# robots", §4.3, Tables 4.1-4.2): HRP-2A pushes from the -x side, HRP-2 pulls from the +x side,
# each driven by the QP without its joint-torque term (eps |phi_ddot|^2, eps = 1e-6, instead); hands welded to the box (§4.2.1).
#   moth run config/scenarios/push-pull-2robots-qp-nojt.yaml --clock stepped --out /tmp/qp-nojt
name: push-pull-2robots-qp-nojt
kind: push_pull
description: two-robot push/pull of a 200 kg box, QP without the joint-torque term (thesis 5.4)
duration_s: 5
executive:
  period_s: 0.001
  clock: stepped
  safe_stop_timeout_s: 1
  # The ODE plant steps beside the generators, as the robots would (rt/README.md, "Concurrent
  # hardware"): it acts on the phi_ref of the previous cycle.
  concurrent_hardware: true
world:
  settle_s: 0.3
  friction: {mu_static: 0.8, mu_kinetic: 0.6}
  stepper: {kind: quick, quick_iterations: 50}
object: {size_m: [1.8, 0.8, 1.0], mass_kg: 200}
robots:
  - name: push
    urdf: ../robots/hrp2a.urdf
    side: minus_x
    posture: &posture {hip_pitch_rad: -0.3, knee_rad: 0.6, ankle_pitch_rad: -0.3,
                       shoulder_pitch_rad: -0.9, elbow_rad: -0.6}
    servo: &servo
      default_gain_Nm_per_rad: 3000
      damping_Nms_per_rad: 10
      groups:
        - {joint: shoulder, gain_Nm_per_rad: 1000, damping_Nms_per_rad: 3}
        - {joint: elbow, gain_Nm_per_rad: 500, damping_Nms_per_rad: 2}
        - {joint: wrist, gain_Nm_per_rad: 100, damping_Nms_per_rad: 0.3}
        - {joint: gripper, gain_Nm_per_rad: 20, damping_Nms_per_rad: 0.03}
        - {joint: neck, gain_Nm_per_rad: 100, damping_Nms_per_rad: 0.5}
    generator: &qp
      kind: qp_no_joint_torque
      hand_virtual_mass_kg: 4000
      foot_virtual_mass_kg: 4000
      hand_ref_offset_m: [0.025, 0, 0]   # p_hand,off of Table 4.2 (world axes: both move +x)
  - name: pull
    urdf: ../robots/hrp2.urdf
    side: plus_x
    posture: *posture
    servo: *servo
    generator: *qp
