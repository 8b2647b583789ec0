#!/usr/bin/python3
"""moth plot: the thesis' figures of a run, drawn from the run's log.csv.

Usage: moth_plot.py RUN_DIR [--out DIR]

RUN_DIR is what `moth run` wrote: summary.json (its "scenario" names the experiment, its "kind"
the scenario kind) and log.csv (one row per cycle: cycle, time_s, then the scenario's signals,
each name ending in its unit). Each experiment gets the figures the thesis ("Massive Object
Transportation by Robots") shows for it, with the same quantities, axes and units.

Space HIL (ch. 2), chosen by the scenario's name:

  hils-validity (sec. 2.4.1)       Fig. 2.8  v_s,r, v_s,c and v_s (x) [m/s] over time [s]
                                   Fig. 2.9  f_s (x) [N] over time [s]
  ff-off / ff-on (sec. 2.4.2)      Fig. 2.10 / 2.11  f_s (x) [N] and x_s (x) [m] over time [s]
  hils1, hils1-* (sec. 2.5.2-3)    Fig. 2.12 slave and virtual arm forces (x) [N]
                                   Fig. 2.13 slave and virtual arm positions (x) [m]
  hils2 (sec. 2.5.4-5)             Fig. 2.14 f_s (x, y, z) [N] and x_s (x) [m]
                                   Fig. 2.15 slave arm reference velocity v_s,r (x) [m/s]
                                   Fig. 2.16 slave and virtual arm forces (x) [N]
                                   Fig. 2.17 slave and virtual arm positions (x) [m]

In HILS 2 the virtual arm's signals are drawn as they arrive on orbit (x_vir(t - t_d),
f_vir(t - t_d)), which is the thesis' "earth time axis shifted by the delay".

Humanoid push/pull (ch. 3-4), for kind "push_pull" (or, in a summary with no "kind", a scenario
named push-*/pull-*). The robots are the log's signal prefixes (`push_`, `pull_`, see
hil/humanoid/README.md "Signals"): one robot gets ch. 3's figures, two robots ch. 4's. `<r>` is
the robot's prefix; forces are f_<part>_{x,y,z}_N (object on hand: world axes; floor on foot:
sole axes), Cond is eq. (4.18), mu f_FSz - sqrt(f_FSx^2 + f_FSy^2):

  one pushing robot (sec. 3.3.2, push-1robot)     one pulling robot (sec. 3.3.3, pull-1robot)
  Fig. 3.5 / 3.17   right hand forces  <r>_f_r_hand_{x,y,z}_N [N]
  Fig. 3.6 / 3.18   left hand forces   <r>_f_l_hand_{x,y,z}_N [N]
  Fig. 3.7 / 3.19   right foot forces  <r>_f_r_foot_{x,y,z}_N [N] and <r>_cond_r_foot_N [N]
  Fig. 3.8 / 3.20   left foot forces   <r>_f_l_foot_{x,y,z}_N [N] and <r>_cond_l_foot_N [N]
  Fig. 3.9 / 3.21   right hand torques <r>_m_r_hand_{x,y,z}_Nm [Nm]
  Fig. 3.10 / 3.22  left hand torques  <r>_m_l_hand_{x,y,z}_Nm [Nm]
  Fig. 3.11 / 3.23  right foot torques <r>_m_r_foot_{x,y,z}_Nm [Nm]
  Fig. 3.12 / 3.24  left foot torques  <r>_m_l_foot_{x,y,z}_Nm [Nm]
  Fig. 3.13 / 3.25  right hand positions <r>_p_r_hand_{x,y,z}_m [m]
  Fig. 3.14 / 3.26  left hand positions  <r>_p_l_hand_{x,y,z}_m [m]
  Fig. 3.15 / 3.27  sensor vs estimated force in the right foot: <r>_f_r_foot_x_N and
                    <r>_f_est_r_foot_x_N [N]; Cond <r>_cond_r_foot_N and <r>_cond_est_r_foot_N [N]

  two robots (sec. 4.3; QP: push-pull-2robots-qp, PD: push-pull-2robots-pd)
  Fig. 4.5          transported distance of the object, object_x_m - its first value [m]
  Fig. 4.6          orientation of the object, object_{roll,pitch,yaw}_rad, object_tilt_rad [rad]
  Fig. 4.7          slipping distance of the pulling robot's right foot (x),
                    pull_p_r_sole_x_m - its first value [m]
  Fig. 4.8 / 4.9    pushing robot's right hand forces (QP / PD), push_f_r_hand_{x,y,z}_N [N]
  Fig. 4.10 / 4.11  pulling robot's right hand forces, pull_f_r_hand_{x,y,z}_N [N]
  Fig. 4.13 / 4.14  pushing robot's right foot forces and Cond, push_f_r_foot_*, push_cond_r_foot_N
  Fig. 4.15 / 4.16  pulling robot's right foot forces and Cond, pull_f_r_foot_*, pull_cond_r_foot_N
  Fig. 4.17 / 4.18  normalised joint torques of the pushing robot's right arm,
                    push_tau_norm_<joint> [-] for every r_shoulder*/r_elbow/r_wrist*/r_gripper joint
  Fig. 4.19 / 4.20  the same, pulling robot's right arm (pull_tau_norm_*)
  Fig. 4.21 / 4.22  normalised joint torques of the pushing robot's right leg,
                    push_tau_norm_<joint> for every r_hip*/r_knee/r_ankle* joint
  Fig. 4.23 / 4.24  the same, pulling robot's right leg

The generator (the figure number of the QP or the PD version, and the caption's "(QP)" or
"(PD)") comes from the scenario name: a "pd" word is the PD of eq. (4.17), "nojt" the QP
without the joint torque objective (drawn with the QP numbers, captioned "(QP w/o JT)"),
anything else the QP. Every joint torque figure has every joint of its limb in one axes (thin
lines) and the +-1 bounds dashed. The joint lists come from the log's header, so robots with
other arms (a wrist roll) are drawn as they are.

Not drawn (no counterpart in the log):
  Fig. 3.16  pulling simulation overview: snapshots of the simulator's 3D view, not a signal
             (likewise Fig. 3.4 for pushing, and Fig. 4.4 for two robots).
  Fig. 4.12  rotational changes of the object: a sketch of the object pivoting about its
             bottom edge (a) and rotating backward (b), not a time series; its angles are
             Fig. 4.6's.
  Figs. 4.5-4.7 compare a QP and a PD run in one axes; a run folder holds one run, so each is
             drawn with this run's curve only (plot the QP and the PD run to compare them).
  Figs. 4.25-4.26 (PD without the torque limit): no scenario runs the PD without the clamp of
             eq. (4.14).

Every figure is 960 x 720 px (6.4 x 4.8 in at 150 dpi). Prints each written path; exit status 2
for bad input (missing files, an experiment with no thesis figure, a column a figure needs
missing: checked for every figure before any is drawn). Only the columns the figures need are
read from log.csv (a two-robot log has 425 columns).
"""

import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

DPI = 150
SIZE_IN = (6.4, 4.8)


class BadInput(Exception):
    pass


def read_header(path):
    try:
        with open(path, newline="") as f:
            return next(csv.reader(f))
    except OSError as e:
        raise BadInput(f"{path}: cannot read the log ({e.strerror})")
    except StopIteration:
        raise BadInput(f"{path}: empty log (no header)")


def load_log(path, wanted=None):
    """{column: [values]} of the columns in `wanted` (every column if None), in one pass."""
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            names = list(header) if wanted is None else [n for n in header if n in wanted]
            index = [header.index(n) for n in names]
            columns = [[] for _ in names]
            width = len(header)
            for line_no, row in enumerate(reader, start=2):
                if len(row) != width:
                    raise BadInput(f"{path}:{line_no}: expected {width} values, got {len(row)}")
                for values, i in zip(columns, index):
                    values.append(float(row[i]))
    except OSError as e:
        raise BadInput(f"{path}: cannot read the log ({e.strerror})")
    except StopIteration:
        raise BadInput(f"{path}: empty log (no header)")
    except ValueError as e:
        raise BadInput(f"{path}: a value is not a number ({e})")
    return dict(zip(names, columns))


class Log:
    def __init__(self, path, wanted=None):
        self.path = path
        self.columns = load_log(path, wanted)

    def __getitem__(self, name):
        if name not in self.columns:
            raise BadInput(f"{self.path}: no column '{name}' (this figure needs it)")
        return self.columns[name]


def figure(title, rows=1):
    fig, axes = plt.subplots(rows, 1, figsize=SIZE_IN, dpi=DPI, sharex=True, squeeze=False)
    fig.suptitle(title, fontsize=10)
    return fig, [a[0] for a in axes]


def finish(fig, axes, path):
    for ax in axes:
        ax.grid(True, alpha=0.3)
        if ax.get_legend() is None and ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, loc="best")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def fig_velocity(log, out, number, title):
    fig, (ax,) = figure(f"Fig. {number}: {title}")
    t = log["time_s"]
    ax.plot(t, log["v_s_r_x_mps"], label="$v_{s,r}$ (reference)")
    ax.plot(t, log["v_s_c_x_mps"], label="$v_{s,c}$ (command)")
    ax.plot(t, log["v_s_x_mps"], label="$v_s$ (measured)")
    ax.set_ylabel("velocity (x) [m/s]")
    return finish(fig, [ax], out)


def fig_force(log, out, number, title):
    fig, (ax,) = figure(f"Fig. {number}: {title}")
    ax.plot(log["time_s"], log["f_s_x_N"], label="$f_s$ (slave arm)")
    ax.set_ylabel("force (x) [N]")
    return finish(fig, [ax], out)


def fig_force_and_position(log, out, number, title, axes3=False):
    fig, (top, bottom) = figure(f"Fig. {number}: {title}", rows=2)
    t = log["time_s"]
    for axis in ("x", "y", "z") if axes3 else ("x",):
        top.plot(t, log[f"f_s_{axis}_N"], label=f"$f_s$ ({axis})")
    top.set_ylabel("force [N]" if axes3 else "force (x) [N]")
    bottom.plot(t, log["x_s_x_m"], color="tab:red", label="$x_s$ (x)")
    bottom.set_ylabel("position (x) [m]")
    return finish(fig, [top, bottom], out)


def fig_slave_virtual(log, out, number, title, slave, virtual, ylabel, virtual_label):
    fig, (ax,) = figure(f"Fig. {number}: {title}")
    t = log["time_s"]
    ax.plot(t, log[slave], label="slave arm")
    ax.plot(t, log[virtual], "--", label=virtual_label)
    ax.set_ylabel(ylabel)
    return finish(fig, [ax], out)


def fig_reference_velocity(log, out, number, title):
    fig, (ax,) = figure(f"Fig. {number}: {title}")
    ax.plot(log["time_s"], log["v_s_r_x_mps"], label="$v_{s,r}$ (teleoperation)")
    ax.set_ylabel("reference velocity (x) [m/s]")
    return finish(fig, [ax], out)


def figures_for(scenario):
    """(file stem, drawing function) for each thesis figure of `scenario`."""
    if scenario == "hils-validity":
        return [
            ("fig2_08_velocity", lambda l, p: fig_velocity(
                l, p, "2.8", "$v_{s,c}$ and $v_{s,r}$ (x-axis) comparison")),
            ("fig2_09_force", lambda l, p: fig_force(l, p, "2.9", "Force of slave arm (x-axis)")),
        ]
    if scenario in ("ff-off", "ff-on"):
        number, title = (("2.10", "Force and position of slave arm without force feedback")
                         if scenario == "ff-off" else
                         ("2.11", "Force and position of slave arm with force feedback"))
        stem = "fig2_10_force_position" if scenario == "ff-off" else "fig2_11_force_position"
        return [(stem, lambda l, p: fig_force_and_position(l, p, number, title))]
    if scenario == "hils1" or scenario.startswith("hils1-"):
        return [
            ("fig2_12_forces", lambda l, p: fig_slave_virtual(
                l, p, "2.12", f"Slave arm and virtual arm forces (x-axis) ({scenario})",
                "f_s_x_N", "f_vir_x_N", "force (x) [N]", "virtual arm")),
            ("fig2_13_positions", lambda l, p: fig_slave_virtual(
                l, p, "2.13", f"Slave arm and virtual arm positions (x-axis) ({scenario})",
                "x_s_x_m", "x_vir_x_m", "position (x) [m]", "virtual arm")),
        ]
    if scenario == "hils2":
        shifted = "virtual arm (earth time + $t_d$)"
        return [
            ("fig2_14_force_position", lambda l, p: fig_force_and_position(
                l, p, "2.14", "Slave arm force and position (in HILS 2)", axes3=True)),
            ("fig2_15_reference_velocity", lambda l, p: fig_reference_velocity(
                l, p, "2.15", "Slave arm reference velocity (x-axis) (in HILS 2)")),
            ("fig2_16_forces", lambda l, p: fig_slave_virtual(
                l, p, "2.16", "Slave arm and virtual arm forces (x-axis) (in HILS 2)",
                "f_s_x_N", "f_vir_delayed_x_N", "force (x) [N]", shifted)),
            ("fig2_17_positions", lambda l, p: fig_slave_virtual(
                l, p, "2.17", "Slave arm and virtual arm positions (x-axis) (in HILS 2)",
                "x_s_x_m", "x_vir_delayed_x_m", "position (x) [m]", shifted)),
        ]
    return []


# --- Humanoid push/pull (thesis ch. 3-4) ----------------------------------------------------
# Each figure is data (a Spec): its columns are known before the log is read, so a missing one
# is reported before anything is drawn and only the needed columns are loaded.


class Line:
    def __init__(self, column, label, style="-", width=1.2, relative=False, color=None):
        self.column, self.label, self.style, self.width = column, label, style, width
        self.relative = relative  # drawn as the change from the first value
        self.color = color


class Panel:
    def __init__(self, ylabel, lines, zero=False, bounds=(), legend_cols=1):
        self.ylabel, self.lines, self.zero = ylabel, lines, zero
        self.bounds, self.legend_cols = bounds, legend_cols


class Spec:
    def __init__(self, stem, number, caption, panels):
        self.stem, self.number, self.caption, self.panels = stem, number, caption, panels

    def columns(self):
        return [line.column for panel in self.panels for line in panel.lines]


def draw_spec(log, path, spec):
    fig, axes = figure(f"Fig. {spec.number}: {spec.caption}", rows=len(spec.panels))
    t = log["time_s"]
    for ax, panel in zip(axes, spec.panels):
        for line in panel.lines:
            y = log[line.column]
            if line.relative and y:
                y = [v - y[0] for v in y]
            ax.plot(t, y, line.style, lw=line.width, label=line.label, color=line.color)
        if panel.zero:
            ax.axhline(0.0, color="black", lw=0.6)
        for i, bound in enumerate(panel.bounds):
            ax.axhline(bound, color="black", ls="--", lw=0.9,
                       label="$\\pm 1$ (torque limit)" if i == 0 else None)
        ax.set_ylabel(panel.ylabel)
        if panel.legend_cols > 1:
            ax.legend(fontsize=7, loc="best", ncol=panel.legend_cols)
    return finish(fig, axes, path)


ROBOTS = ("push", "pull")
AXES = ("x", "y", "z")
SIDE = {"r": "right", "l": "left"}
ARM = ("shoulder", "elbow", "wrist", "gripper", "hand")
LEG = ("hip", "knee", "ankle")


def xyz(prefix, unit, symbol, sub):
    """The x, y, z columns `prefix`_<axis>_`unit`, labelled $symbol_{sub<axis>}$."""
    return [Line(f"{prefix}_{a}_{unit}", f"${symbol}_{{{sub}{a}}}$") for a in AXES]


def hand_forces(r, side):
    return Panel(f"{SIDE[side]} hand force [N]", xyz(f"{r}_f_{side}_hand", "N", "f", "FS"))


def foot_forces(r, side):
    """The foot's forces and, below, its non-slip index Cond of eq. (4.18) (> 0: no slip)."""
    return [Panel(f"{SIDE[side]} foot force [N]", xyz(f"{r}_f_{side}_foot", "N", "f", "FS")),
            Panel("Cond [N]", [Line(f"{r}_cond_{side}_foot_N", "Cond (eq. 4.18)",
                                    color="tab:red")], zero=True)]


def robots_in(header):
    return [r for r in ROBOTS if any(name.startswith(r + "_") for name in header)]


def limb_joints(header, r, limb):
    prefix = f"{r}_tau_norm_"
    joints = [n[len(prefix):] for n in header if n.startswith(prefix)]
    return [j for j in joints if j.startswith("r_") and j[2:].startswith(limb)]


def torque_panel(header, r, limb, limb_name, figure_number):
    joints = limb_joints(header, r, limb)
    if not joints:
        raise BadInput(f"no column '{r}_tau_norm_r_<{limb_name} joint>' "
                       f"(Fig. {figure_number} needs the {limb_name}'s normalised torques)")
    lines = [Line(f"{r}_tau_norm_{j}", j.replace("_", " "), width=0.7) for j in joints]
    return Panel("normalised joint torque [-]", lines, bounds=(1.0, -1.0), legend_cols=2)


def generator_of(scenario):
    words = scenario.lower().replace("_", "-").split("-")
    if "pd" in words:
        return "PD"
    if "nojt" in words:
        return "QP w/o JT"
    return "QP"


def one_robot_specs(r):
    """Figs. 3.5-3.15 (pushing) or 3.17-3.27 (pulling)."""
    first, verb = (5, "pushing") if r == "push" else (17, "pulling")

    def num(k):
        return f"3.{first + k}", f"fig3_{first + k:02d}"

    specs = []
    for k, (kind, side, panels) in enumerate([
            ("hand forces", "r", [hand_forces(r, "r")]),
            ("hand forces", "l", [hand_forces(r, "l")]),
            ("foot forces", "r", foot_forces(r, "r")),
            ("foot forces", "l", foot_forces(r, "l")),
            ("hand torques", "r", [Panel("right hand torque [Nm]",
                                         xyz(f"{r}_m_r_hand", "Nm", "m", "FS"))]),
            ("hand torques", "l", [Panel("left hand torque [Nm]",
                                         xyz(f"{r}_m_l_hand", "Nm", "m", "FS"))]),
            ("foot torques", "r", [Panel("right foot torque [Nm]",
                                         xyz(f"{r}_m_r_foot", "Nm", "m", "FS"))]),
            ("foot torques", "l", [Panel("left foot torque [Nm]",
                                         xyz(f"{r}_m_l_foot", "Nm", "m", "FS"))]),
            ("hand positions", "r", [Panel("right hand position [m]",
                                           xyz(f"{r}_p_r_hand", "m", "p", "hand,"))]),
            ("hand positions", "l", [Panel("left hand position [m]",
                                           xyz(f"{r}_p_l_hand", "m", "p", "hand,"))])]):
        number, stem = num(k)
        caption = f"{SIDE[side].capitalize()} {kind} ({verb})"
        specs.append(Spec(f"{stem}_{side}_{kind.replace(' ', '_')}", number, caption, panels))
    number, stem = num(10)
    specs.append(Spec(f"{stem}_cond", number,
                      f"The force sensor data vs estimated force in right foot ({verb})", [
                          Panel("right foot force (x) [N]", [
                              Line(f"{r}_f_r_foot_x_N", "$f_{FSx}$ (force sensor)"),
                              Line(f"{r}_f_est_r_foot_x_N", "$f_{Fx}$ (estimated)", "--")]),
                          Panel("Cond [N]", [
                              Line(f"{r}_cond_r_foot_N", "Cond (force sensor)"),
                              Line(f"{r}_cond_est_r_foot_N", "Cond (estimated)", "--")],
                                zero=True)]))
    return specs


def two_robot_specs(header, scenario):
    """Figs. 4.5-4.24 of this run's generator (the QP or the PD numbers)."""
    gen = generator_of(scenario)
    pd = 1 if gen == "PD" else 0  # the PD figure follows its QP twin

    def fig(n):
        return f"4.{n + pd}", f"fig4_{n + pd:02d}"

    specs = [
        Spec("fig4_05_transported_distance", "4.5",
             f"Transported distance of the massive object ({gen})", [
                 Panel("transported distance (x) [m]",
                       [Line("object_x_m", f"object ({gen})", relative=True)])]),
        Spec("fig4_06_object_orientation", "4.6",
             f"Orientation of the massive object during transportation ({gen})", [
                 Panel("orientation [rad]", [
                     Line("object_roll_rad", "roll"), Line("object_pitch_rad", "pitch"),
                     Line("object_yaw_rad", "yaw"),
                     Line("object_tilt_rad", "tilt", "--")])]),
        Spec("fig4_07_pull_r_foot_slip", "4.7",
             f"Slipping distance of the pulling side robot (right foot) using {gen} (x-axis)", [
                 Panel("slipping distance (x) [m]",
                       [Line("pull_p_r_sole_x_m", f"pulling robot, right sole ({gen})",
                             relative=True)])]),
    ]
    robot = {"push": "pushing", "pull": "pulling"}
    for r, hand, foot, arm, leg in (("push", 8, 13, 17, 21), ("pull", 10, 15, 19, 23)):
        who = robot[r]
        number, stem = fig(hand)
        specs.append(Spec(f"{stem}_{r}_r_hand_forces", number,
                          f"Generated forces at the right hand of the {who} robot ({gen})",
                          [hand_forces(r, "r")]))
        number, stem = fig(foot)
        specs.append(Spec(f"{stem}_{r}_r_foot_forces", number,
                          f"Acting forces on the right foot of the {who} robot ({gen})",
                          foot_forces(r, "r")))
        number, stem = fig(arm)
        specs.append(Spec(f"{stem}_{r}_r_arm_torques", number,
                          f"Normalized joint torques of the {who} robot's right arm ({gen})",
                          [torque_panel(header, r, ARM, "right arm", number)]))
        number, stem = fig(leg)
        specs.append(Spec(f"{stem}_{r}_r_leg_torques", number,
                          f"Normalized joint torques of the {who} robot's right leg ({gen})",
                          [torque_panel(header, r, LEG, "right leg", number)]))
    return sorted(specs, key=lambda spec: spec.stem)


PUSH_PULL_NAMES = ("push-", "pull-")


def is_push_pull(summary, scenario):
    kind = summary.get("kind")
    if isinstance(kind, str):
        return kind == "push_pull"
    return scenario.startswith(PUSH_PULL_NAMES)


def push_pull_plan(log_path, scenario):
    """[(stem, draw)] and the log (only the figures' columns read) of a push/pull run."""
    header = read_header(log_path)
    robots = robots_in(header)
    if len(robots) == 1:
        specs = one_robot_specs(robots[0])
    elif len(robots) == 2:
        specs = two_robot_specs(header, scenario)
    else:
        raise BadInput(f"{log_path}: no push_ or pull_ signals (a push/pull log names each "
                       "robot's signals push_* or pull_*)")
    present = set(header)
    for spec in specs:
        for column in ["time_s"] + spec.columns():
            if column not in present:
                raise BadInput(f"{log_path}: no column '{column}' "
                               f"(Fig. {spec.number} needs it)")
    wanted = {"time_s"}.union(*(spec.columns() for spec in specs))
    log = Log(log_path, wanted)
    return [(spec.stem, lambda l, p, spec=spec: draw_spec(l, p, spec)) for spec in specs], log


KNOWN = "hils-validity, ff-off, ff-on, hils1, hils1-*, hils2, kind push_pull"


def main(argv):
    args = argv[1:]
    out_dir = None
    if "--out" in args:
        i = args.index("--out")
        if i + 1 >= len(args):
            raise BadInput("--out: expected a folder")
        out_dir = args[i + 1]
        del args[i:i + 2]
    if len(args) != 1:
        raise BadInput("usage: moth plot RUN_DIR [--out DIR]")
    run_dir = args[0]
    summary_path = os.path.join(run_dir, "summary.json")
    try:
        with open(summary_path) as f:
            summary = json.load(f)
    except OSError as e:
        raise BadInput(f"{summary_path}: cannot read ({e.strerror}); is {run_dir} a moth run folder?")
    except json.JSONDecodeError as e:
        raise BadInput(f"{summary_path}:{e.lineno}:{e.colno}: not valid JSON ({e.msg})")
    scenario = summary.get("scenario")
    if not isinstance(scenario, str):
        raise BadInput(f"{summary_path}: no \"scenario\" name")
    log_path = os.path.join(run_dir, "log.csv")
    if is_push_pull(summary, scenario):
        plan, log = push_pull_plan(log_path, scenario)
    else:
        plan = figures_for(scenario)
        if not plan:
            raise BadInput(f"{summary_path}: scenario '{scenario}' has no thesis figure "
                           f"(figures exist for: {KNOWN})")
        log = Log(log_path)
    out_dir = out_dir or run_dir
    os.makedirs(out_dir, exist_ok=True)
    for stem, draw in plan:
        print(draw(log, os.path.join(out_dir, f"{stem}.png")))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except BadInput as e:
        print(f"moth plot: {e}", file=sys.stderr)
        sys.exit(2)
