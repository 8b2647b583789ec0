# The slave rig fitted to the thesis' chapter 2 figures (§2.4.1, §2.4.2, §2.5):
#   moth fit config/fits/ch2-slave-rig.yaml
# writes config/rig/slave-rig.yaml (every space HIL scenario's slave rig) with the table of each
# figure in its header. tools/fit/README.md explains the residual, the weights and what pulls
# against what.
name: ch2-slave-rig
description: grip stiffness, grip damping and arm lag against the thesis' ch. 2 figures
base: ../rig/slave-rig.yaml
output: ../rig/slave-rig.yaml
scenarios:
  - ../scenarios/hils-validity.yaml
  - ../scenarios/ff-off.yaml
  - ../scenarios/ff-on.yaml
  - ../scenarios/hils1.yaml
  - ../scenarios/hils2.yaml
parameters:
  # x, y and z together: every ch. 2 experiment moves along x, so y and z cannot be told apart
  # from it; an isotropic grip is the assumption a rig engineer would make.
  - {name: grip_stiffness_N_per_m, key: grip.stiffness, axes: [0, 1, 2],
     min: 3.0e3, max: 1.0e5, start: 1.1e4, scale: log}
  - {name: grip_damping_Ns_per_m, key: grip.damping, axes: [0, 1, 2],
     min: 10, max: 2000, start: 300, scale: log}
  - {name: arm_lag_s, key: slave_arm.time_constant_s, min: 0.002, max: 0.3, start: 0.01,
     scale: log}
figures:
  # §2.4.1: the measured impulse, 5 % below m dv; moth's HIL payload integrates the measured
  # force, so its impulse is m dv by construction (the criterion below): shown, not fitted.
  - {name: "§2.4.1 impulse to settle [Ns]", value: hils-validity:impulse_measured_Ns,
     thesis: 28.43, weight: 0}
  - {name: "§2.4.1 time to settle [s]", value: hils-validity:settle_time_s, thesis: 9.5,
     weight: 0}
  - {name: "§2.4.2 no feedback: max force [N]", value: ff-off:max_force_N, thesis: 23}
  - {name: "§2.4.2 no feedback: MSE [N^2]", value: ff-off:force_mse_N2, thesis: 15.35}
  - {name: "§2.4.2 with feedback: max force [N]", value: ff-on:max_force_N, thesis: 18}
  - {name: "§2.4.2 with feedback: MSE [N^2]", value: ff-on:force_mse_N2, thesis: 5.41}
  - {name: "§2.5.5 HILS 2: max force [N]", value: hils2:max_force_N, thesis: 28}
  - {name: "§2.5.5 HILS 2: max position error [m]", value: hils2:max_position_error_m,
     thesis: 0.002}
relations:
  - {name: "§2.5.5 HILS 1 error <= HILS 2 error", left: hils1:max_position_error_m, op: "<=",
     right: hils2:max_position_error_m}
  - {name: "§2.5.5 HILS 2 error <= 2 mm", left: hils2:max_position_error_m, op: "<=",
     right_value: 0.002}
  - {name: "§2.4.2 feedback lowers the max force", left: ff-on:max_force_N, op: "<=",
     right: ff-off:max_force_N}
  - {name: "§2.4.2 feedback lowers the MSE", left: ff-on:force_mse_N2, op: "<=",
     right: ff-off:force_mse_N2}
  - {name: "§2.4.1 impulse within 1 % of m dv", left: hils-validity:impulse_measured_Ns,
     op: within, right: hils-validity:momentum_required_Ns, tolerance: 0.01}
search: {max_evaluations: 120, relative_tolerance: 1.0e-4, initial_step: 0.15}
