#!/usr/bin/python3
"""moth plot: the thesis' figures of a space HIL run, drawn from the run's log.csv.

Usage: moth_plot.py RUN_DIR [--out DIR]

RUN_DIR is what `moth run` wrote: summary.json (its "scenario" names the experiment) and
log.csv (one row per cycle: cycle, time_s, then the scenario's signals, each name ending in its
unit). Each experiment gets the figures the thesis ("Massive Object Transportation by Robots",
ch. 2) shows for it, with the same quantities, axes and units:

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
f_vir(t - t_d)), which is the thesis' "earth time axis shifted by the delay". Every figure is
960 x 720 px (6.4 x 4.8 in at 150 dpi). Prints each written path; exit status 2 for bad input
(missing files, an experiment with no thesis figure, a column the figure needs missing).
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


def load_log(path):
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            columns = {name: [] for name in header}
            names = list(header)
            for line_no, row in enumerate(reader, start=2):
                if len(row) != len(names):
                    raise BadInput(f"{path}:{line_no}: expected {len(names)} values, got {len(row)}")
                for name, value in zip(names, row):
                    columns[name].append(float(value))
    except OSError as e:
        raise BadInput(f"{path}: cannot read the log ({e.strerror})")
    except StopIteration:
        raise BadInput(f"{path}: empty log (no header)")
    except ValueError as e:
        raise BadInput(f"{path}: a value is not a number ({e})")
    return columns


class Log:
    def __init__(self, path):
        self.path = path
        self.columns = load_log(path)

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
        if ax.get_legend_handles_labels()[0]:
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


KNOWN = "hils-validity, ff-off, ff-on, hils1, hils1-*, hils2"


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
    plan = figures_for(scenario)
    if not plan:
        raise BadInput(f"{summary_path}: scenario '{scenario}' has no thesis figure "
                       f"(figures exist for: {KNOWN})")
    log = Log(os.path.join(run_dir, "log.csv"))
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
