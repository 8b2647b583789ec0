# The slave side of the simulated space-HIL rig: the slave arm, the grip it holds through the
# F/T sensor, and the sensor's measurement errors. Where each number comes from:
# plant/rig/README.md ("Slave arm, grip and F/T sensor"). The thesis measures none of them
# directly; these are plausible for such a rig, and two are fitted to the thesis' own results.
name: slave-rig
slave_arm:
  # First-order lag of the end effector's velocity behind v_s,c (a velocity-servoed 7-DOF arm
  # with harmonic drives, ~16 Hz bandwidth). The appendix's v_s ~ v_s,c is the limit T -> 0.
  time_constant_s: 0.01
  # Commanded-speed limits [m/s x3, rad/s x3]; exceeding one trips the arm (a fault).
  max_speed: [0.25, 0.25, 0.25, 1.0, 1.0, 1.0]
grip:
  # The chain hand - grasp - F/T sensor - grip as one spring-damper [N/m x3, Nm/rad x3].
  stiffness: [5.0e4, 5.0e4, 5.0e4, 100, 100, 100]
  damping: [300, 300, 300, 5, 5, 5]
ft_sensor:
  # Residual offset after taring [N x3, Nm x3].
  bias: [0.10, -0.06, 0.08, 0.004, -0.003, 0.002]
  # White noise per 1 kHz sample, standard deviation.
  noise_std: [0.03, 0.03, 0.03, 0.0015, 0.0015, 0.0015]
  # One count of the converter.
  resolution: [0.025, 0.025, 0.025, 0.00125, 0.00125, 0.00125]
  # Rated range; beyond it the reading saturates: an overload fault.
  range: [660, 660, 1980, 60, 60, 60]
  seed: 1
