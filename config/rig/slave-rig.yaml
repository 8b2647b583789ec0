# Fitted by `moth fit config/fits/ch2-slave-rig.yaml`: grip stiffness, grip damping and arm lag against the thesis' ch. 2 figures
# Search: NLopt Nelder-Mead, 66 evaluations, converged (objective tolerance); residual 0.9199 (start 1.0568)
#
# Free parameters (fitted, start, bounds):
#   grip_stiffness_N_per_m (grip.stiffness): 11929, start 11000, [3000, 1e+05] log
#   grip_damping_Ns_per_m (grip.damping): 278.45, start 300, [10, 2000] log
#   arm_lag_s (slave_arm.time_constant_s): 0.0051494, start 0.01, [0.002, 0.3] log
#
# Figures: thesis | fitted (diff) | residual term, weight:
#   §2.4.1 impulse to settle [Ns]: 28.43 | 29.992 (+5.5 %) | 0, w 0
#   §2.4.1 time to settle [s]: 9.5 | 8.221 (-13.5 %) | 0, w 0
#   §2.4.2 no feedback: max force [N]: 23 | 22.688 (-1.4 %) | 0.0001845, w 1
#   §2.4.2 no feedback: MSE [N^2]: 15.35 | 15.504 (+1.0 %) | 0.00010008, w 1
#   §2.4.2 with feedback: max force [N]: 18 | 9.3127 (-48.3 %) | 0.23293, w 1
#   §2.4.2 with feedback: MSE [N^2]: 5.41 | 0.94645 (-82.5 %) | 0.68072, w 1
#   §2.5.5 HILS 2: max force [N]: 28 | 26.125 (-6.7 %) | 0.0044839, w 1
#   §2.5.5 HILS 2: max position error [m]: 0.002 | 0.0019229 (-3.9 %) | 0.0014869, w 1
#
# Criteria (fitted):
#   §2.5.5 HILS 1 error <= HILS 2 error: 0.00094202 <= 0.0019229 holds
#   §2.5.5 HILS 2 error <= 2 mm: 0.0019229 <= 0.002 holds
#   §2.4.2 feedback lowers the max force: 9.3127 <= 22.688 holds
#   §2.4.2 feedback lowers the MSE: 0.94645 <= 15.504 holds
#   §2.4.1 impulse within 1 % of m dv: 29.992 ~ 30 holds
#
# Written by moth fit: edit the fit file and run it again rather than this file. What each
# value stands for and where it comes from: plant/rig/README.md ("Slave arm, grip and F/T
# sensor").
name: slave-rig
slave_arm:
  # First-order lag of the end effector's velocity behind v_s,c [s].
  time_constant_s: 0.005149403479962446
  # Commanded-speed limits [m/s x3, rad/s x3]; exceeding one trips the arm (a fault).
  max_speed: [0.25, 0.25, 0.25, 1, 1, 1]
grip:
  # The chain hand - grasp - F/T sensor - grip as one spring-damper [N/m x3, Nm/rad x3]
  # and [N s/m x3, Nm s/rad x3].
  stiffness: [11928.935314217235, 11928.935314217235, 11928.935314217235, 100, 100, 100]
  damping: [278.4528610775383, 278.4528610775383, 278.4528610775383, 5, 5, 5]
ft_sensor:
  # Residual offset after taring [N x3, Nm x3].
  bias: [0.1, -0.06, 0.08, 0.004, -0.003, 0.002]
  # White noise per 1 kHz sample, standard deviation.
  noise_std: [0.03, 0.03, 0.03, 0.0015, 0.0015, 0.0015]
  # One count of the converter.
  resolution: [0.025, 0.025, 0.025, 0.00125, 0.00125, 0.00125]
  # Rated range; beyond it the reading saturates: an overload fault.
  range: [660, 660, 1980, 60, 60, 60]
  seed: 1
