# The X-Y table and the HEXA table of the hybrid simulator (thesis §2.3.1, Fig. 2.3) as servos:
# response = transport delay + low-order lag; workspace and speed limits (exceeding one is a
# fault, never a clamp). Where each number comes from: plant/rig/README.md ("Default table
# parameters"). The thesis gives none of them; these are plausible for such a rig, not measured.
xy_table:
  response:
    # None in the servo model: the CAN frames make the 2 cycles at 1 kHz (the command goes out in
    # cycle k, the drive latches it at SYNC k+1, and the encoder position that answers SYNC k+1
    # is read in cycle k+2; hil/space/README.md, "Timing"). A delay here would count twice.
    transport_delay_s: 0
    # Heavy ball-screw stage carrying the HEXA: position loop ~40 Hz, damping 0.7.
    dynamics: second_order
    natural_frequency_hz: 40
    damping_ratio: 0.7
  # Effective (low-frequency) delay with the frames' 2 ms: 0.002 + 2*0.7/(2*pi*40) = 0.00757 s.
  min_m: [-1.0, -1.0]
  max_m: [1.0, 1.0]
  max_speed_mps: [0.5, 0.5]
hexa_table:
  response:
    transport_delay_s: 0              # the frames make it, as for the X-Y table
    # Light platform: ~160 Hz position bandwidth, a 1 ms first-order lag. Effective delay
    # 3 ms, the figure of the CoR check in control/dtc/README.md ("Table response delay and the
    # CoR": published CoR 1.0928 at 3 ms).
    dynamics: first_order
    time_constant_s: 0.001
  # [x y z roll pitch yaw] about its home on the X-Y carriage (m, rad): a mid-size hexapod
  # (+-100 mm, +-15 deg), speeds 0.2 m/s and 0.5 rad/s.
  min: [-0.1, -0.1, -0.1, -0.26, -0.26, -0.26]
  max: [0.1, 0.1, 0.1, 0.26, 0.26, 0.26]
  max_speed: [0.2, 0.2, 0.2, 0.5, 0.5, 0.5]
