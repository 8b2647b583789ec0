#!/usr/bin/env python3
"""Writes config/robots/hrp2.urdf and config/robots/hrp2a.urdf from the tables below.

Not part of the build: the URDFs are checked in. Re-run after editing a table:
    python3 config/robots/gen_hrp2.py
The model is authored here from public figures (see SOURCES); no one else's model file was used.
Every link's inertia is that of a solid box of the stated size, so it is positive definite and
satisfies the triangle inequality by construction.
"""
import math
import os

SOURCES = """
  Sources of the figures (P = published, T = thesis, E = estimate made here):
  [K04] K. Kaneko et al., "Humanoid robot HRP-2", Proc. IEEE ICRA 2004: overall height
        1539 mm, width 621 mm, total mass 58 kg including batteries, 30 DOF split as
        head 2, chest (waist) 2, arm 2 x 6, hand 2 x 1, leg 2 x 6; harmonic-drive joints;
        cantilevered crotch (hip yaw axes offset from the leg line).            (P)
  [K02] K. Kaneko et al., "Design of advanced leg module for humanoid robotics project of
        METI", Proc. IEEE ICRA 2002: HRP-2 leg module; thigh and shank of 0.30 m. (P)
  [T]   The thesis "Massive Object Transportation by Robots" (J. Yang), ch. 3-5: HRP-2 30 DOF, HRP-2A 32 DOF, both
        simulated in OpenHRP; Jacobians "waist to foot" and "chest to hand" (so the root
        link is the waist and the arms hang from the chest); wrist force sensors; robot
        mass about a third of 200 kg; friction 0.8 static / 0.6 kinetic.    (T)
  [E]   Everything else: the split of the 58 kg over the links, link box sizes (inertias),
        the hip/shoulder/neck offsets, velocity and torque limits, and the exact joint
        ranges (chosen to resemble the ranges reported for HRP-2 in [K04], not copied from
        any model file).                                                  (E)
  Foot sole 0.24 m x 0.14 m: HRP-2 class figure given in the moth issue 4 brief.  (P/E)
"""

# Geometry, metres, in the waist frame at the zero pose (x forward, y left, z up; legs
# straight, arms hanging along the body). Sole plane at z = 0 when the waist origin is at
# z = WAIST_Z.
ANKLE_TO_SOLE = 0.105   # E: ankle axes above the sole
SHANK = 0.300           # P [K02]
THIGH = 0.300           # P [K02]
HIP_Y = 0.060           # E: hip yaw axis lateral offset (cantilevered crotch [K04])
HIP_YAW_Z = -0.050      # E: hip yaw joint below the waist origin
HIP_ROLL_Z = -0.055     # E: hip roll/pitch below the hip yaw joint
WAIST_Z = ANKLE_TO_SOLE + SHANK + THIGH - HIP_YAW_Z - HIP_ROLL_Z  # 0.810
CHEST_Z = 0.350         # E: chest yaw/pitch joints above the waist origin
SHOULDER_Y = 0.250      # E: from width 621 mm [K04] minus the arm's half width
SHOULDER_Z = 0.100      # E: shoulder above the chest joints
UPPER_ARM = 0.250       # E
FOREARM = 0.250         # E: elbow to wrist pitch axis
WRIST_YAW_Z = -0.100    # E: forearm-rotation joint below the elbow
HAND_Z = -0.120         # E: grasp point (hand frame) below the wrist pitch axis
NECK_Z = 0.160          # E: neck yaw/pitch above the chest joints
HEIGHT = 1.539          # P [K04]
HEAD_TOP_Z = HEIGHT - (WAIST_Z + CHEST_Z + NECK_Z)  # 0.219
FOOT = (0.240, 0.140)   # sole length x width
FOOT_DX = 0.015         # E: sole centre ahead of the ankle (longer toe than heel)
FOOT_DY = 0.015         # E: sole centre outboard of the ankle, so the feet do not overlap
SOLE_THICKNESS = 0.020  # E: collision box thickness; its bottom face is the sole plane

D2R = math.pi / 180.0

# Joint limits: (lower_deg, upper_deg, velocity_rad_s, effort_Nm) for the LEFT side; the right
# side mirrors roll and yaw ranges ([lo, hi] -> [-hi, -lo]), pitch ranges are the same.
# All ranges are E in the HRP-2 style of [K04]; velocities and efforts are E, sized for a
# 58 kg robot with harmonic drives (legs ~ 2-3x the static gravity torque of a half-squat).
LIMITS = {
    "hip_yaw": (-30, 45, 4.0, 90.0),
    "hip_roll": (-25, 35, 4.0, 200.0),
    "hip_pitch": (-125, 42, 4.5, 220.0),
    "knee": (-2, 150, 5.0, 300.0),
    "ankle_pitch": (-75, 42, 4.5, 200.0),
    "ankle_roll": (-20, 35, 4.0, 120.0),
    "chest_yaw": (-45, 45, 2.5, 120.0),
    "chest_pitch": (-5, 60, 2.5, 250.0),
    "neck_yaw": (-45, 45, 5.0, 10.0),
    "neck_pitch": (-30, 45, 5.0, 10.0),
    "shoulder_pitch": (-179.9, 60, 4.0, 80.0),
    "shoulder_roll": (-10, 95, 4.0, 80.0),
    "shoulder_yaw": (-92, 92, 5.0, 45.0),
    "elbow": (-130, 2, 5.0, 60.0),
    "wrist_yaw": (-165, 165, 6.0, 20.0),
    "wrist_pitch": (-90, 60, 6.0, 20.0),
    "wrist_roll": (-80, 80, 6.0, 20.0),  # HRP-2A only
    "gripper": (-16, 60, 3.0, 8.0),
}

AXES = {"yaw": (0, 0, 1), "roll": (1, 0, 0), "pitch": (0, 1, 0)}


def fmt(v):
    s = "%.6f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(v):
    return " ".join(fmt(x) for x in v)


class Link:
    def __init__(self, name, mass=None, com=(0, 0, 0), box=None, note="", collision=None):
        self.name, self.mass, self.com, self.box, self.note = name, mass, com, box, note
        self.collision = collision  # (xyz, size) of a collision box, or None

    def xml(self):
        out = ["  <link name=\"%s\">" % self.name]
        if self.note:
            out.append("    <!-- %s -->" % self.note)
        if self.mass is not None:
            sx, sy, sz = self.box
            m = self.mass
            ixx = m * (sy * sy + sz * sz) / 12.0
            iyy = m * (sx * sx + sz * sz) / 12.0
            izz = m * (sx * sx + sy * sy) / 12.0
            out.append("    <inertial>  <!-- E: solid box %s m -->" % vec(self.box))
            out.append("      <origin xyz=\"%s\" rpy=\"0 0 0\"/>" % vec(self.com))
            out.append("      <mass value=\"%s\"/>" % fmt(m))
            out.append("      <inertia ixx=\"%.6g\" ixy=\"0\" ixz=\"0\" iyy=\"%.6g\" iyz=\"0\" "
                       "izz=\"%.6g\"/>" % (ixx, iyy, izz))
            out.append("    </inertial>")
        if self.collision is not None:
            xyz, size = self.collision
            out.append("    <collision name=\"%s_sole\">" % self.name)
            out.append("      <origin xyz=\"%s\" rpy=\"0 0 0\"/>" % vec(xyz))
            out.append("      <geometry><box size=\"%s\"/></geometry>" % vec(size))
            out.append("    </collision>")
        out.append("  </link>")
        return "\n".join(out)


class Joint:
    def __init__(self, name, parent, child, xyz, kind=None, side="", limit_key=None, note=""):
        self.name, self.parent, self.child, self.xyz = name, parent, child, xyz
        self.kind, self.side, self.limit_key, self.note = kind, side, limit_key, note

    def xml(self):
        jtype = "fixed" if self.kind is None else "revolute"
        out = ["  <joint name=\"%s\" type=\"%s\">" % (self.name, jtype)]
        if self.note:
            out.append("    <!-- %s -->" % self.note)
        out.append("    <parent link=\"%s\"/>" % self.parent)
        out.append("    <child link=\"%s\"/>" % self.child)
        out.append("    <origin xyz=\"%s\" rpy=\"0 0 0\"/>" % vec(self.xyz))
        if self.kind is not None:
            out.append("    <axis xyz=\"%s\"/>" % vec(AXES[self.kind]))
            lo, hi, vel, eff = LIMITS[self.limit_key]
            if self.side == "r" and self.kind in ("roll", "yaw"):
                lo, hi = -hi, -lo
            out.append("    <limit lower=\"%.4f\" upper=\"%.4f\" velocity=\"%s\" effort=\"%s\"/>"
                       % (lo * D2R, hi * D2R, fmt(vel), fmt(eff)))
        out.append("  </joint>")
        return "\n".join(out)


def build(variant):
    """Returns the links and joints, in document order, for variant 'hrp2' (30 DOF) or 'hrp2a' (32 DOF)."""
    elements = []  # links and joints in document order

    def L(*a, **k):
        elements.append(Link(*a, **k))

    def J(*a, **k):
        elements.append(Joint(*a, **k))

    # Mass budget (E), kg: waist 11.0, chest 1.0 + 16.1, neck/head 0.3 + 1.7,
    # each leg 9.4, each arm 4.55 -> 58.0 total (P [K04]).
    L("waist", 11.0, (-0.01, 0, 0.02), (0.20, 0.28, 0.15),
      "root link (base). E: pelvis frame, hip actuators' housings, battery share")
    J("chest_yaw", "waist", "chest_yaw_link", (0, 0, CHEST_Z), "yaw", limit_key="chest_yaw")
    L("chest_yaw_link", 1.0, (0, 0, 0), (0.10, 0.10, 0.08))
    J("chest_pitch", "chest_yaw_link", "chest", (0, 0, 0), "pitch", limit_key="chest_pitch")
    L("chest", 16.1, (-0.03, 0, 0.12), (0.25, 0.36, 0.30),
      "E: torso with the control computers (backpack) and shoulder actuators")
    J("neck_yaw", "chest", "neck_yaw_link", (0, 0, NECK_Z), "yaw", limit_key="neck_yaw")
    L("neck_yaw_link", 0.3, (0, 0, 0), (0.05, 0.05, 0.05))
    J("neck_pitch", "neck_yaw_link", "head", (0, 0, 0), "pitch", limit_key="neck_pitch")
    L("head", 1.7, (0.01, 0, 0.10), (0.18, 0.16, 0.20), "E: head with stereo cameras")
    J("head_top_joint", "head", "head_top", (0, 0, HEAD_TOP_Z),
      note="frame: top of the head; head_top.z - sole.z = 1.539 m at the zero pose [K04]")
    L("head_top", note="frame only (no mass)")

    for side, sgn in (("l", 1.0), ("r", -1.0)):
        # Arm: shoulder pitch, roll, yaw; elbow pitch; wrist yaw (forearm rotation), wrist
        # pitch [K04]; HRP-2A adds wrist roll; 1-DOF gripper [K04].
        J(side + "_shoulder_pitch", "chest", side + "_shoulder_pitch_link",
          (0, sgn * SHOULDER_Y, SHOULDER_Z), "pitch", side, "shoulder_pitch")
        L(side + "_shoulder_pitch_link", 0.6, (0, 0, 0), (0.08, 0.08, 0.08))
        J(side + "_shoulder_roll", side + "_shoulder_pitch_link", side + "_shoulder_roll_link",
          (0, 0, 0), "roll", side, "shoulder_roll")
        L(side + "_shoulder_roll_link", 0.7, (0, 0, -0.04), (0.08, 0.08, 0.10))
        J(side + "_shoulder_yaw", side + "_shoulder_roll_link", side + "_upper_arm",
          (0, 0, 0), "yaw", side, "shoulder_yaw")
        L(side + "_upper_arm", 1.2, (0, 0, -0.13), (0.08, 0.08, 0.20))
        J(side + "_elbow", side + "_upper_arm", side + "_forearm", (0, 0, -UPPER_ARM),
          "pitch", side, "elbow")
        L(side + "_forearm", 0.8, (0, 0, -0.05), (0.07, 0.07, 0.10))
        J(side + "_wrist_yaw", side + "_forearm", side + "_wrist_yaw_link",
          (0, 0, WRIST_YAW_Z), "yaw", side, "wrist_yaw")
        L(side + "_wrist_yaw_link", 0.6, (0, 0, -0.07), (0.06, 0.06, 0.15))
        J(side + "_wrist_pitch", side + "_wrist_yaw_link", side + "_wrist_pitch_link",
          (0, 0, -(FOREARM + WRIST_YAW_Z)), "pitch", side, "wrist_pitch")
        if variant == "hrp2":
            L(side + "_wrist_pitch_link", 0.5, (0, 0, -0.06), (0.05, 0.08, 0.10),
              "E: palm with the wrist force sensor")
            palm = side + "_wrist_pitch_link"
        else:
            # HRP-2A: the 0.5 kg palm is split into a wrist pitch gimbal and a roll stage,
            # so the total mass stays 58 kg (the thesis gives no HRP-2A mass).
            L(side + "_wrist_pitch_link", 0.2, (0, 0, 0), (0.05, 0.06, 0.04),
              "E: HRP-2A wrist gimbal between the pitch and roll axes")
            J(side + "_wrist_roll", side + "_wrist_pitch_link", side + "_wrist_roll_link",
              (0, 0, 0), "roll", side, "wrist_roll",
              note="HRP-2A extra DOF: wrist roll; its axis meets the wrist yaw and pitch axes "
                   "(spherical wrist), see README.md")
            L(side + "_wrist_roll_link", 0.3, (0, 0, -0.06), (0.05, 0.08, 0.10),
              "E: palm with the wrist force sensor")
            palm = side + "_wrist_roll_link"
        J(side + "_gripper", palm, side + "_gripper_link", (0, -sgn * 0.03, -0.05), "roll",
          side, "gripper", note="1-DOF hand [K04]: one finger closing against the palm")
        L(side + "_gripper_link", 0.15, (0, 0, -0.04), (0.02, 0.03, 0.08))
        J(side + "_hand_joint", palm, side + "_hand", (0, 0, HAND_Z),
          note="frame: grasp point; hand force/Jacobian reference (thesis p_hand)")
        L(side + "_hand", note="frame only (no mass)")

    for side, sgn in (("l", 1.0), ("r", -1.0)):
        # Leg: hip yaw, roll, pitch; knee pitch; ankle pitch, roll [K04].
        J(side + "_hip_yaw", "waist", side + "_hip_yaw_link", (0, sgn * HIP_Y, HIP_YAW_Z),
          "yaw", side, "hip_yaw")
        L(side + "_hip_yaw_link", 1.0, (0, 0, -0.03), (0.10, 0.08, 0.06))
        J(side + "_hip_roll", side + "_hip_yaw_link", side + "_hip_roll_link",
          (0, 0, HIP_ROLL_Z), "roll", side, "hip_roll")
        L(side + "_hip_roll_link", 1.2, (0, 0, 0), (0.10, 0.10, 0.10))
        J(side + "_hip_pitch", side + "_hip_roll_link", side + "_thigh", (0, 0, 0), "pitch",
          side, "hip_pitch")
        L(side + "_thigh", 3.0, (0, 0, -0.15), (0.12, 0.10, 0.30))
        J(side + "_knee", side + "_thigh", side + "_shank", (0, 0, -THIGH), "pitch", side,
          "knee")
        L(side + "_shank", 2.3, (0, 0, -0.13), (0.11, 0.09, 0.30))
        J(side + "_ankle_pitch", side + "_shank", side + "_ankle_link", (0, 0, -SHANK),
          "pitch", side, "ankle_pitch")
        L(side + "_ankle_link", 0.6, (0, 0, 0), (0.06, 0.06, 0.06))
        J(side + "_ankle_roll", side + "_ankle_link", side + "_foot", (0, 0, 0), "roll", side,
          "ankle_roll")
        sole_xyz = (FOOT_DX, sgn * FOOT_DY, -ANKLE_TO_SOLE + SOLE_THICKNESS / 2)
        L(side + "_foot", 1.3, (FOOT_DX, sgn * FOOT_DY, -0.075), (0.24, 0.14, 0.06),
          "E: foot with the ankle force sensor; the collision box's bottom face is the sole",
          collision=(sole_xyz, (FOOT[0], FOOT[1], SOLE_THICKNESS)))
        J(side + "_sole_joint", side + "_foot", side + "_sole", (0, 0, -ANKLE_TO_SOLE),
          note="frame: sole plane, directly below the ankle axes (contact reference)")
        L(side + "_sole", note="frame only (no mass)")
    return elements


HEADER = {
    "hrp2": "HRP-2-class humanoid, 30 DOF (the thesis' pulling robot).",
    "hrp2a": "HRP-2A-class humanoid, 32 DOF (the thesis' pushing robot): HRP-2 plus a wrist\n"
             "  roll joint on each arm (7-DOF arms). Why wrist roll: see README.md.",
}


def write(variant, path):
    elements = build(variant)
    movable = sum(1 for e in elements if isinstance(e, Joint) and e.kind is not None)
    mass = sum(e.mass for e in elements if isinstance(e, Link) and e.mass is not None)
    out = ["<?xml version=\"1.0\"?>",
           "<!-- Generated by config/robots/gen_hrp2.py; edit the script, not this file.",
           "  " + HEADER[variant],
           "  %d movable joints, total mass %.2f kg, height %.3f m (sole to head_top) at the"
           % (movable, mass, HEIGHT),
           "  zero pose. Units: m, kg, kg m^2, rad, rad/s, N m.",
           SOURCES.rstrip(),
           "-->",
           "<robot name=\"%s\">" % variant]
    for e in elements:
        out.append(e.xml())
    out.append("</robot>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    print("%s: %d DOF, %.2f kg" % (path, movable, mass))


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    write("hrp2", os.path.join(here, "hrp2.urdf"))
    write("hrp2a", os.path.join(here, "hrp2a.urdf"))
