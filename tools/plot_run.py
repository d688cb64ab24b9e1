#!/usr/bin/env python3
"""Plots of one run against its reference data, as PNGs in <run>/plots/.

usage: tools/plot_run.py RUN_FOLDER

Reads RUN_FOLDER/run.json (the scene and its validation), probes.csv and
bodies.csv, and the reference data copied into scenes/reference/ (each
folder's README cites its source):

  dam-break-on-obstacle  heights.png: H1-H4 against the SPHERIC Test 2
                         experiment (Kleefsman et al. 2005; its columns
                         labelled H1 and H3 are swapped, as the scene's
                         validation documents); pressures.png: P1-P4, the
                         probe and its 5 ms running mean, against it
  dam-break              front.png: the surge front Z = x/a against
                         T = t sqrt(2g/a), with Martin & Moyce 1952's points
  floating-box           draft.png: each box's draft with Archimedes' line;
                         motion.png: heave and tilt against time
  hydrostatic-tank       floor-pressure.png: the floor load and the fluid
                         pressure at the floor against rho0 g H

matplotlib's Agg backend draws them, so no X server is needed. Each PNG is
written under a temporary name and renamed. Prints one line per PNG; exits
2 with one line when the run folder cannot be read, 3 when matplotlib is
missing (Debian: python3-matplotlib), 4 when the run has no reference to
plot against (a column shape Martin & Moyce did not measure, custom probes).
"""

import csv
import json
import math
import os
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
REFERENCE = ROOT / "scenes" / "reference"
GRAVITY = 9.81


def fail(code, message):
    print(f"plot_run: {message}", file=sys.stderr)
    sys.exit(code)


try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    fail(3, "matplotlib is not installed (Debian: apt-get install python3-matplotlib); no plots written")


def read_table(path):
    """Columns of a CSV file with a header, as {name: [float, ...]}."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        columns = {name: [] for name in header}
        for row in reader:
            if len(row) != len(header):
                continue
            for name, value in zip(header, row):
                columns[name].append(float(value))
    return columns


def running_mean(times, values, window):
    """Mean of `values` over the `window` seconds up to each time."""
    out, start, total = [], 0, 0.0
    for k, (t, v) in enumerate(zip(times, values)):
        total += v
        while times[start] < t - window:
            total -= values[start]
            start += 1
        out.append(total / (k - start + 1))
    return out


def save(figure, folder, name):
    path = folder / name
    temporary = folder / f".{name}.tmp-{os.getpid()}.png"
    figure.savefig(temporary, dpi=110)
    plt.close(figure)
    temporary.replace(path)
    print(f"plot_run: wrote {path}")


def title_of(run):
    solver = run.get("solver", "?")
    dx = run.get("parameters", {}).get("dx", float("nan"))
    return f"{run['scene']}: {solver}, dx {dx:.4g} m"


def finish_grid(figure, axes, t, title):
    """Shared time axis, grids, one legend and the title of a 2 x 2 figure."""
    for ax in axes.flat:
        ax.set_xlim(0, max(t[-1], 0.5))
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    axes.flat[0].legend(loc="upper right", fontsize=8)
    figure.suptitle(title)
    figure.tight_layout()


def plot_spheric(run, probes, folder):
    validation = run.get("validation", {})
    experiment = read_table(REFERENCE / validation["reference"])
    t_exp = experiment["time_s"]
    # The experiment's columns labelled H1 and H3 hold the probes at
    # x = 1.488 m and x = 0.496 m (arrival times), so ours swap.
    data_height = {"H1": "H3_m", "H2": "H2_m", "H3": "H1_m", "H4": "H4_m"}
    t = probes["time_s"]
    figure, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    for ax, name in zip(axes.flat, ["H1", "H2", "H3", "H4"]):
        if f"{name}_m" not in probes:
            continue
        ax.plot(t_exp, experiment[data_height[name]], color="0.3", lw=1, label="experiment (Kleefsman 2005)")
        ax.plot(t, probes[f"{name}_m"], color="tab:blue", lw=1.2, label="simulation")
        rms = validation.get("height_rms_error_0_2s", {}).get(name)
        ax.set_title(f"{name}" + (f": RMS {rms:.3f} m" if rms is not None else ""))
        ax.set_ylabel("water height [m]")
    finish_grid(figure, axes, t, title_of(run) + ": water heights")
    save(figure, folder, "heights.png")

    figure, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    for ax, name in zip(axes.flat, ["P1", "P2", "P3", "P4"]):
        if f"{name}_Pa" not in probes:
            continue
        ax.plot(t_exp, [p / 1000 for p in experiment[f"{name}_Pa"]], color="0.3", lw=1, label="experiment")
        ax.plot(t, [p / 1000 for p in probes[f"{name}_Pa"]], color="tab:orange", lw=0.6, alpha=0.6,
                label="simulation, point value")
        mean = running_mean(t, probes[f"{name}_Pa"], 0.005)
        ax.plot(t, [p / 1000 for p in mean], color="tab:red", lw=1.3, label="simulation, 5 ms mean")
        ax.set_title(name)
        ax.set_ylabel("pressure [kPa]")
    p1 = validation.get("P1")
    note = ""
    if p1:
        note = f": P1 peak {p1['simulated_peak_pa'] / 1000:.1f} kPa (measured {p1['measured_peak_pa'] / 1000:.1f})"
    finish_grid(figure, axes, t, title_of(run) + ": pressures on the obstacle" + note)
    save(figure, folder, "pressures.png")


def plot_front(run, probes, folder):
    validation = run.get("validation", {})
    a = validation["column_width_m"]
    scale = math.sqrt(2 * GRAVITY / a)
    reference = read_table(REFERENCE / validation["reference"])
    # The reference's range, and a little more: the front stops at the far wall.
    t_max = 1.15 * max(reference["T_t_sqrt_2g_over_a"])
    points = [(t * scale, x / a) for t, x in zip(probes["time_s"], probes["front_x_m"]) if t * scale <= t_max]
    figure, ax = plt.subplots(figsize=(7, 5))
    ax.plot([p[0] for p in points], [p[1] for p in points], color="tab:blue", label="simulation")
    ax.plot(reference["T_t_sqrt_2g_over_a"], reference["Z_front_over_a"], "o", color="0.2", ms=5,
            label="Martin & Moyce 1952")
    ax.axvline(3.4, color="0.5", ls=":", label="RMS window ends (T = 3.4)")
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z = front x / a")
    ax.set_xlim(0, t_max)
    rms = validation.get("front_rms_error_Z")
    ax.set_title(title_of(run) + (f": RMS {rms:.3f}" if rms is not None else ""))
    ax.grid(alpha=0.3)
    ax.legend()
    figure.tight_layout()
    save(figure, folder, "front.png")


def tilt_degrees(w, x, y, z):
    """Angle between the body's z axis and the world's."""
    zz = 1 - 2 * (x * x + y * y)
    return math.degrees(math.acos(max(-1.0, min(1.0, zz))))


def plot_floating(run, probes, bodies, folder):
    validation = run.get("validation", {})
    expected = validation["archimedes_draft"]
    t = probes["time_s"]
    boxes = sorted(int(name.split("_")[1]) for name in probes if name.startswith("draft_"))
    figure, ax = plt.subplots(figsize=(7, 4.5))
    for b in boxes:
        ax.plot(t, probes[f"draft_{b}_m"], lw=1.3, label=f"box {b}")
    ax.axhline(expected, color="0.2", ls="--", label=f"Archimedes {expected:.4f} m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("draft [m]")
    settled = "settled" if validation.get("settled") else "not settled"
    ax.set_title(title_of(run) + f": draft ({settled} at the end)")
    ax.grid(alpha=0.3)
    ax.legend()
    figure.tight_layout()
    save(figure, folder, "draft.png")
    if not bodies:
        return
    figure, (heave, tilt) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    tb = bodies["time_s"]
    for b in boxes:
        z = bodies[f"z_{b}_m"]
        heave.plot(tb, [v - z[0] for v in z], lw=1.3, label=f"box {b}")
        q = [bodies[f"{c}_{b}"] for c in ("qw", "qx", "qy", "qz")]
        tilt.plot(tb, [tilt_degrees(*v) for v in zip(*q)], lw=1.3, label=f"box {b}")
    heave.set_ylabel("heave z - z(0) [m]")
    tilt.set_ylabel("tilt [deg]")
    tilt.set_xlabel("time [s]")
    for ax in (heave, tilt):
        ax.grid(alpha=0.3)
    heave.legend()
    heave.set_title(title_of(run) + ": motion")
    figure.tight_layout()
    save(figure, folder, "motion.png")


def plot_tank(run, probes, folder):
    validation = run.get("validation", {})
    expected = validation["expected_bottom_pressure"]
    t = probes["time_s"]
    figure, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(t, probes["floor_pressure_Pa"], lw=1.2, label="floor load / area")
    ax.plot(t, probes["fluid_pressure_at_floor_Pa"], lw=1.2, label="fluid pressure extrapolated to the floor")
    ax.axhline(expected, color="0.2", ls="--", label=f"rho0 g H = {expected:.1f} Pa")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("pressure [Pa]")
    ax.set_ylim(0, 1.5 * expected)
    ax.set_title(title_of(run) + ": still water")
    ax.grid(alpha=0.3)
    ax.legend()
    figure.tight_layout()
    save(figure, folder, "floor-pressure.png")


def main():
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        fail(2, "usage: tools/plot_run.py RUN_FOLDER")
    run_folder = pathlib.Path(sys.argv[1])
    try:
        run = json.loads((run_folder / "run.json").read_text())
        probes = read_table(run_folder / "probes.csv")
        bodies = read_table(run_folder / "bodies.csv") if (run_folder / "bodies.csv").exists() else None
    except (OSError, ValueError, StopIteration) as error:
        fail(2, f"cannot read the run in '{run_folder}': {error}")
    if len(probes.get("time_s", [])) < 2:
        fail(2, f"'{run_folder}/probes.csv' holds fewer than two rows: nothing to plot")
    folder = run_folder / "plots"
    folder.mkdir(exist_ok=True)
    scene = run.get("scene")
    validation = run.get("validation", {})
    try:
        if scene == "dam-break-on-obstacle" and "reference" in validation:
            plot_spheric(run, probes, folder)
        elif scene == "dam-break" and "column_width_m" in validation:
            plot_front(run, probes, folder)
        elif scene == "floating-box" and "archimedes_draft" in validation:
            plot_floating(run, probes, bodies, folder)
        elif scene == "hydrostatic-tank" and "expected_bottom_pressure" in validation:
            plot_tank(run, probes, folder)
        else:
            fail(4, f"no reference data for this run of {scene} (see its validation in run.json): no plots")
    except (OSError, KeyError, ValueError) as error:
        fail(2, f"cannot plot the run in '{run_folder}': {error!r}")


if __name__ == "__main__":
    main()
