# Gains of the teleoperation laws, thesis Table 2.2 ("Gain parameters of the experiment"), used
# by every §2.4-2.5 experiment ("the same gain parameters ... were employed", §2.5.1).
# Six-vectors [x y z roll pitch yaw]; Table 2.2's rotational entries are 0.
#
# K_v in Table 2.2 is eq. 2.2's K_c, the coupling ("restraint") gain of the slave arm to the
# delayed virtual arm, K_c B (x_vir(t - t_d) - x_s(t)):
#  - it is the only gain of Table 2.2 that eq. 2.2-2.5 do not name, and K_c the only gain of
#    eq. 2.2 that Table 2.2 does not list (K_s, D, K_t, D_t match by name);
#  - its unit must turn a pose error into a velocity, 1/s, and 80/1000 is written like K_s's
#    1/1400: a ratio, 0.08 1/s. The "v" reads as the virtual arm it couples to;
#  - 0.08 1/s is a 12.5 s time constant, slow beside the force loop (m K_s = 2.1-4.3 s for
#    3000-6000 kg): the coupling removes the drift between slave and virtual arm that modelling
#    errors cause (§2.3.2) without overriding the force mitigation. Read as 80 1/s instead, the
#    slave would be a 12.5 ms position servo of the virtual arm, and the slave's force in §2.5
#    could not show oscillations that the virtual arm does not have (Fig. 2.12, 2.16).
name: thesis-table-2.2
source: "thesis Table 2.2; G chosen here (the thesis gives no value)"
# G, the master-to-slave force scale (eq. 2.1). Not in the thesis. 10: the operator's 1.4 N on
# the joystick's NANO 5/4 sensor (§2.2.4; a comfortable push) asks the slave for 14 N, which is
# v_s,r = K_s G f_m = 0.01 m/s, the §2.4-2.5 reference speed.
force_scale: [10, 10, 10, 10, 10, 10]
# K_s = diag(1/1400, 1/1400, 1/1400, 0, 0, 0) m/s per N.
force_feedback_gain_mps_per_N: [7.142857142857143e-4, 7.142857142857143e-4, 7.142857142857143e-4, 0, 0, 0]
# K_c = Table 2.2's K_v = diag(80/1000 ...) 1/s (see above).
coupling_gain_per_s: [0.08, 0.08, 0.08, 0, 0, 0]
# D = diag(0.3, 0.3, 0.3, 0, 0, 0), dimensionless (acts on a velocity difference).
damping: [0.3, 0.3, 0.3, 0, 0, 0]
# K_t, D_t: the virtual contact of eq. 2.7 (N/m, Ns/m).
contact_stiffness_N_per_m: [746000, 746000, 746000, 0, 0, 0]
contact_damping_Ns_per_m: [1000, 1000, 1000, 0, 0, 0]
