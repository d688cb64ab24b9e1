#!/usr/bin/env python3
"""Run time against error: runs the validation scenes at three resolutions with
each solver, one run after the other, and writes run-time-vs-error.csv, one PNG
per case (error against wall time, log-log, one line per solver, points
labelled with dx) and a Markdown table (printed, and saved as
run-time-vs-error.md) with a line naming the machine.

usage: tools/bench_accuracy.py [--quick | --full] [--cases CASE ...] [--solvers SOLVER ...]
       [--dx DX ...] [--end-time SECONDS] [--threads 2] [--build build] [--out results/bench] [--timeout SECONDS]
       [--dry-run] [--estimate QUICK_CSV] [--plot-only]
Cases: hydrostatic-tank, dam-break, dam-break-2d (the same column with --dimensions 2),
dam-break-on-obstacle, floating-box, wave-flume (Ren et al. 2015's box in waves, 2D),
wave-decay (the same waves without the box: their loss of height along the flume),
speed (the dam break of docs/performance.md, a 1 x 1 x 1.5 m column in a 4 x 1.5 m tank at dx 0.025,
96k fluid particles, 1.5 s, DFSPH and WCSPH, three runs each: the median's wall per
simulated second, updates/s, bytes per particle, per-phase shares, and from the frames
the mean compression, front x and highest particle at 0.5, 1.0 and 1.5 s; ~20 min),
speed-cfl (its DFSPH run at CFL 0.6 instead of 0.4, once: ~1 min), speed-relaxation
(its DFSPH run with Jacobi relaxation 0.6 instead of 0.5, three runs: ~5 min), speed-million
(the same dam break at dx 0.0115, a million fluid particles, DFSPH, its first 60 steps: bytes per
particle and density iterations; ~3 min).
--full runs the finer resolutions of the cases that have them (SPHERIC Test 2
at 0.55/15, /20 and /30: about an hour and a half on 2 cores with all three solvers).
The scenes must be built (tools/dev bench builds them and runs this script).
--plot-only redraws the PNGs and the table from an existing CSV in --out.
PNGs need Debian's python3-vtk9 (and xvfb-run without a display); without
them the CSV and the table are still written.
"""
import argparse
import csv
import datetime
import json
import math
import os
import pathlib
import platform
import shutil
import subprocess
import sys
import time

SOLVERS = ["wcsph", "dfsph", "classic"]
A = 0.05715  # Martin & Moyce column width [m]
SPHERIC = 0.55  # SPHERIC Test 2 column height [m]


def hydrostatic_metrics(run):
    v = run.get("validation", {})
    out = {}
    if "floor_pressure_error" in v:
        out["floor_pressure_error"] = abs(v["floor_pressure_error"])
    return out


def dam_break_metrics(run):
    v = run.get("validation", {})
    return {"front_rms_error_Z": v["front_rms_error_Z"]} if "front_rms_error_Z" in v else {}


def obstacle_metrics(run):
    v = run.get("validation", {})
    out = {}
    heights = v.get("height_rms_error_0_2s", {})
    if heights:
        out["height_rms_mean_m"] = sum(heights.values()) / len(heights)
    if "P1" in v and v["P1"].get("measured_peak_pa", 0) > 0:
        out["p1_peak_error"] = abs(v["P1"]["peak_error"])
    if "P1_patch" in v and v["P1_patch"].get("measured_peak_pa", 0) > 0:
        out["p1_patch_peak_error"] = abs(v["P1_patch"]["peak_error"])
        if "plateau_error" in v["P1_patch"]:
            out["p1_patch_plateau_error"] = abs(v["P1_patch"]["plateau_error"])
        if "impact_time_error_s" in v["P1_patch"]:
            out["p1_impact_time_error_s"] = v["P1"].get("impact_time_error_s", v["P1_patch"]["impact_time_error_s"])
    return out


def floating_metrics(run):
    v = run.get("validation", {})
    if "archimedes_draft" not in v or not v.get("draft"):
        return {}
    expected = v["archimedes_draft"]
    out = {"draft_error": max(abs(d - expected) for d in v["draft"]) / expected}
    if v.get("draft_by_fluid_volume"):  # against the level of the fluid's own volume, not the probe's
        out["draft_error_by_volume"] = max(abs(d - expected) for d in v["draft_by_fluid_volume"]) / expected
    return out


def flume_metrics(run):
    v = run.get("validation", {})
    out = {}
    if "gauge_1" in v:
        out["wave_height_error"] = abs(v["gauge_1"]["error"])
    for name, unit in (("surge", "m"), ("heave", "m"), ("roll", "deg")):
        if name in v:
            out[f"{name}_rms_{unit}"] = v[name]["rms_error"]
    return out


def speed_metrics(run):
    out = {}
    if run.get("simulated_time", 0) > 0:
        out["wall_per_simulated_second"] = run["wall_seconds"] / run["simulated_time"]
    memory = run.get("memory", {})
    if memory.get("bytes_per_fluid_particle", 0) > 0:
        out["bytes_per_particle"] = memory["bytes_per_fluid_particle"]
    phases, wall = run.get("phase_seconds", {}), run.get("wall_seconds", 0)
    if wall > 0:
        for name in ("neighbor_search", "pressure", "forces", "output"):
            if name in phases:
                out[f"{name}_share"] = phases[name] / wall
    iterations = run.get("pressure_iterations", {}).get("density_iterations", {})
    if "mean" in iterations:
        out["density_iterations"] = iterations["mean"]
    return out


def frame_metrics(folder, times, rest_density=1000.0):
    """Mean compression, front x and top z at `times` from the run's frames
    (tools/frame_stats.py); {} without VTK or frames."""
    try:
        sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
        import frame_stats
        frames = frame_stats.series_frames([str(folder)])
        out = {}
        for t in times:
            found = frame_stats.nearest_frame(frames, t, 0.01)
            if found is None:
                continue
            points, density = frame_stats.read_frame(found[1], "density")
            key = f"{t:.1f}".replace(".", "_")
            figures = frame_stats.figures(points, density, rest_density)
            for name, value in zip(("compression", "median_density", "front_x", "top_z"), figures):
                out[f"{name}_{key}s"] = value
        return out
    except (ImportError, OSError, ValueError) as e:
        print(f"bench: no frame figures for {folder}: {e}", file=sys.stderr)
        return {}


def wave_decay_metrics(run):
    d = run.get("validation", {}).get("wave_decay")
    if not d:
        return {}
    return {"wave_decay_per_m": d["rate_per_m"],
            "wave_decay_over_viscous": d["rate_per_m"] / d["viscous_rate_per_m"] if d["viscous_rate_per_m"] > 0 else 0}


def speed_case(solvers, extra_flags=(), repeats=3):
    """The 96k-particle dam break of docs/performance.md (1 x 1 x 1.5 m column, 4 x 1.5 m tank,
    dx 0.025, 1.5 s; dx 0.05 and 0.5 s with --quick) with `solvers` and `extra_flags`."""
    return {
        "scene": "dam-break", "solvers": solvers,
        "flags": ["--column-width", "1", "--column-height", "1", "--tank-length", "4", "--tank-width", "1.5",
                  *extra_flags],
        "dx": [0.025], "end": 1.5, "repeats": repeats,
        "quick_dx": [0.05], "quick_end": 0.5, "quick_repeats": 1,
        "fps": 50, "frame_times": [0.5, 1.0, 1.5], "metrics": speed_metrics,
        "plots": ["compression_0_5s"],
        "labels": {"compression_0_5s": "mean compression max(rho/rho0 - 1, 0) at t = 0.5 s"},
    }


# Each case: scene, resolutions and end time of the default and the quick set,
# extra flags, how to read its error metrics from run.json (the first is plotted
# and used for the table's error column), and a note on what they measure.
CASES = {
    "hydrostatic-tank": {
        "scene": "hydrostatic-tank",
        "dx": [0.04, 0.03, 0.02], "end": 1.5,
        "quick_dx": [0.08, 0.06, 0.05], "quick_end": 0.6,
        "fps": 1, "metrics": hydrostatic_metrics,
        "plots": ["floor_pressure_error", "mean_density_error"],
        "labels": {"floor_pressure_error": "|floor pressure error| (rel. to rho0 g H)",
                   "mean_density_error": "mean density error (rel.)"},
    },
    "dam-break": {
        "scene": "dam-break",
        "dx": [A / 10, A / 15, A / 20], "end": 0.3,
        "quick_dx": [A / 6, A / 8, A / 10], "quick_end": 0.2,
        "fps": 5, "metrics": dam_break_metrics,
        "plots": ["front_rms_error_Z"],
        "labels": {"front_rms_error_Z": "front RMS error in Z = x/a (Martin & Moyce, T <= 3.4)"},
    },
    "dam-break-2d": {
        # The same column in the x-z plane (--dimensions 2), H/dx = 2a/dx from 24 (a whole a/dx) to 100
        # (200 in --full); WCSPH only (DFSPH has no 2D form yet).
        "scene": "dam-break", "flags": ["--dimensions", "2"], "solvers": ["wcsph", "classic"],
        "dx": [2 * A / 24, 2 * A / 50, 2 * A / 100], "end": 0.3,
        "quick_dx": [2 * A / 24, 2 * A / 40, 2 * A / 50], "quick_end": 0.2,
        "full_dx": [2 * A / 24, 2 * A / 50, 2 * A / 100, 2 * A / 200],
        "fps": 5, "metrics": dam_break_metrics,
        "plots": ["front_rms_error_Z"],
        "labels": {"front_rms_error_Z": "front RMS error in Z = x/a (Martin & Moyce, T <= 3.4), 2D"},
    },
    "dam-break-on-obstacle": {
        "scene": "dam-break-on-obstacle",
        # 0.55/5 (DFSPH), 0.55/7 (WCSPH, DFSPH) and 0.55/8 (all three) blow up (left-domain,
        # runaway-speed) before 1 s; 0.55/6, /10 and /12 ran 1 s with each solver.
        "dx": [SPHERIC / 10, SPHERIC / 12, SPHERIC / 15], "end": 2.0,
        "quick_dx": [SPHERIC / 6, SPHERIC / 10], "quick_end": 0.6,
        # The benchmark's own resolution is 0.55/30 (108k fluid particles).
        "full_dx": [SPHERIC / 15, SPHERIC / 20, SPHERIC / 30],
        "fps": 1, "metrics": obstacle_metrics,
        "plots": ["height_rms_mean_m", "p1_peak_error", "p1_patch_peak_error"],
        "labels": {"height_rms_mean_m": "mean height RMS error H1-H4 [m] (0-2 s, or the run)",
                   "p1_peak_error": "|P1 peak error| (point probe, rel. to measured)",
                   "p1_patch_peak_error": "|P1 peak error| (sensor patch, rel. to measured)"},
    },
    "floating-box": {
        "scene": "floating-box",
        "dx": [0.05, 0.04, 0.03], "end": 2.0,
        # dx 0.05 is the coarsest the scene takes (2 dx <= the box's 0.1 m).
        "quick_dx": [0.05, 0.045, 0.04], "quick_end": 0.6,
        "fps": 1, "metrics": floating_metrics,
        "plots": ["draft_error", "draft_error_by_volume"],
        "labels": {"draft_error": "|draft - Archimedes| / Archimedes (probe level)",
                   "draft_error_by_volume": "|draft - Archimedes| / Archimedes (level of the fluid's volume)"},
    },
    "wave-flume": {
        # Ren et al. 2015's box in regular waves (the scene's defaults, 2D): dx 0.03 is the coarsest
        # the paddle's stroke leaves room for; 0.01 m (~15 min on 2 cores) in --full.
        "scene": "wave-flume", "solvers": ["wcsph"],
        "dx": [0.03, 0.02], "end": 9.0,
        "quick_dx": [0.03], "quick_end": 5.0,
        "full_dx": [0.03, 0.02, 0.01],
        "fps": 1, "metrics": flume_metrics,
        "plots": ["wave_height_error", "roll_rms_deg"],
        "labels": {"wave_height_error": "|wave height at gauge 1 - target| / target",
                   "roll_rms_deg": "roll RMS error vs Ren et al. 2015 [deg]"},
    },
    "wave-decay": {
        # The same waves in the flume without the box: how fast their height falls along six gauges
        # (x = 0.6 to 3.0 m), against linear viscous decay at the model's own viscosity.
        "scene": "wave-flume", "solvers": ["wcsph"],
        "flags": ["--no-box", "--gauges", "0.6,1.0,1.5,2.0,2.5,3.0"],
        "dx": [0.03, 0.02], "end": 7.0,
        "quick_dx": [0.03], "quick_end": 7.0,
        "full_dx": [0.03, 0.02, 0.01],
        "fps": 1, "metrics": wave_decay_metrics,
        "plots": ["wave_decay_per_m", "wave_decay_over_viscous"],
        "labels": {"wave_decay_per_m": "wave height decay rate along the flume [1/m]",
                   "wave_decay_over_viscous": "decay rate / linear viscous rate 2 nu k^2 / c_g"},
    },
    # Issue 16's side-by-side case (SPlisHSPlasH's figures in docs/performance.md): the scene's
    # default output rate, as a user runs it; the median of three runs (one with --quick).
    "speed": speed_case(["dfsph", "wcsph"]),
    # The same DFSPH run at CFL 0.6 (the default is 0.4): what longer steps would buy. Measured: at
    # 0.6 (and 0.5) a particle leaves through the far wall at the impact, t = 0.76 s; one run.
    "speed-cfl": speed_case(["dfsph"], ["--cfl", "0.6"], repeats=1),
    # With Jacobi relaxation 0.6 instead of 0.5 (--relaxation): fewer iterations, and the bench
    # shows what they do to compression and flow. 0.75 and 1.0 diverged at once.
    "speed-relaxation": speed_case(["dfsph"], ["--relaxation", "0.6"]),
    # Issue 16's memory goal: the same dam break with a million fluid particles (dx 0.0115 m, the
    # column 87 particles deep), DFSPH, its first 60 steps (~3 min on 2 cores; dx 0.025 with
    # --quick): bytes per particle at that size, and that a column this deep starts cleanly.
    "speed-million": {
        "scene": "dam-break", "solvers": ["dfsph"],
        "flags": ["--column-width", "1", "--column-height", "1", "--tank-length", "4", "--tank-width", "1.5",
                  "--max-steps", "60"],
        "dx": [0.0115], "end": 1.5, "quick_dx": [0.025], "quick_end": 1.5,
        "fps": 1, "metrics": speed_metrics,
        "plots": ["bytes_per_particle"],
        "labels": {"bytes_per_particle": "peak resident bytes per fluid particle"},
    },
}
SPEED_METRICS = ["wall_per_simulated_second", "bytes_per_particle", "neighbor_search_share", "pressure_share",
                 "forces_share", "output_share", "density_iterations", "compression_0_5s", "compression_1_0s",
                 "compression_1_5s", "median_density_0_5s", "median_density_1_0s", "median_density_1_5s", "front_x_0_5s", "front_x_1_0s", "front_x_1_5s", "top_z_1_5s", "wall_runs"]
METRICS = ["floor_pressure_error", "front_rms_error_Z", "height_rms_mean_m", "p1_peak_error", "p1_patch_peak_error",
           "p1_patch_plateau_error", "p1_impact_time_error_s", "draft_error", "draft_error_by_volume", "wave_height_error", "surge_rms_m",
           "heave_rms_m", "roll_rms_deg", "wave_decay_per_m", "wave_decay_over_viscous", "mean_density_error", "max_density_error"
           ] + SPEED_METRICS
COLUMNS = ["case", "solver", "dx", "fluid_particles", "steps", "simulated_time", "wall_seconds",
           "particle_updates_per_second", "status", "exit_code"] + METRICS + ["process_seconds", "threads"]
CSV_NAME = "run-time-vs-error.csv"
MD_NAME = "run-time-vs-error.md"
COLOURS = {"wcsph": (31, 119, 180), "dfsph": (214, 39, 40), "classic": (44, 160, 44)}


def cpu_model():
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def machine_line(threads, set_name, total_seconds):
    return (f"Measured on {cpu_model()}, {os.cpu_count()} cores, --threads {threads}, "
            f"{datetime.date.today().isoformat()}, {set_name} set, {total_seconds / 60:.1f} min in all.")


def run_one(scene_path, case, solver, dx, end, fps, threads, out_dir, timeout, repeat=0):
    folder = out_dir / "runs" / case / (f"{solver}-dx{dx:.5f}" + (f"-run{repeat + 1}" if repeat else ""))
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    command = [str(scene_path), "--solver", solver, "--dx", repr(dx), "--end-time", repr(end),
               "--threads", str(threads), "--fps", str(fps), "--out", str(folder)] + CASES[case].get("flags", [])
    (folder / "command.txt").write_text(" ".join(command) + "\n")
    start = time.monotonic()
    try:
        with open(folder / "log.txt", "w") as log:
            code = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT, timeout=timeout).returncode
    except subprocess.TimeoutExpired:
        code = None
    process_seconds = time.monotonic() - start
    figures = frame_metrics(folder, [t for t in CASES[case]["frame_times"] if t <= end + 1e-9]) \
        if code == 0 and "frame_times" in CASES[case] else {}
    for frame in folder.glob("*.vtp"):  # keep run.json, probes.csv, bodies.csv and the log, not the frames
        frame.unlink()
    row = {"case": case, "solver": solver, "dx": f"{dx:.6g}", "process_seconds": f"{process_seconds:.2f}",
           "threads": str(threads), "exit_code": "" if code is None else str(code)}
    run_json = folder / "run.json"
    run = json.loads(run_json.read_text()) if run_json.exists() else None
    if run:
        row.update({"fluid_particles": str(run["particles"]["fluid"]), "steps": str(run["steps"]),
                    "simulated_time": f"{run['simulated_time']:.4g}", "wall_seconds": f"{run['wall_seconds']:.2f}",
                    "particle_updates_per_second": f"{run['particle_updates_per_second']:.4g}",
                    "mean_density_error": f"{run['density_error']['mean']:.4g}",
                    "max_density_error": f"{run['density_error']['max']:.4g}"})
        for name, value in list(CASES[case]["metrics"](run).items()) + list(figures.items()):
            row[name] = f"{value:.4g}"
    last_line = ""
    try:
        lines = [l for l in (folder / "log.txt").read_text(errors="replace").splitlines() if l.strip()]
        last_line = lines[-1] if lines else ""
    except OSError:
        pass
    if code is None:
        row["status"] = f"timeout after {timeout:g} s"
    elif code == 0:
        missing = [m for m in CASES[case]["plots"] if m not in row]
        row["status"] = "ok" if not missing else "ok, no " + " ".join(missing)
    elif code == 3 and run and "failure" in run:
        f = run["failure"]
        row["status"] = f"blow-up at t = {f['time']:.3g} s (step {f['step']}): {f['check']}"
    elif code == 2:
        row["status"] = "bad input: " + last_line
    else:
        row["status"] = f"failed with exit code {code}: {last_line}"
    row["status"] = row["status"].replace("\n", " ")[:200]
    return row


def median_run(runs):
    """The run of median wall time among repeated runs (all of them if any
    failed: the first failure), with every run's wall time in wall_runs."""
    if len(runs) == 1:
        return runs[0]
    failed = [r for r in runs if not r.get("status", "").startswith("ok") or not r.get("wall_seconds")]
    if failed:
        return failed[0]
    ordered = sorted(runs, key=lambda r: float(r["wall_seconds"]))
    row = dict(ordered[len(ordered) // 2])
    row["wall_runs"] = ";".join(r["wall_seconds"] for r in runs)
    row["status"] = f"ok, median of {len(runs)}"
    return row


def write_csv(path, rows):
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row.get(k, "") for k in COLUMNS})
    tmp.replace(path)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fmt(row, name, scale=1.0, digits=3, suffix=""):
    value = row.get(name, "")
    if value == "":
        return "–"
    return f"{float(value) * scale:.{digits}g}{suffix}"


def speed_summary(row):
    """The speed case's figures in one cell: wall per simulated second, memory,
    phase shares and, at 0.5 / 1.0 / 1.5 s, compression and front."""
    def series(prefix, scale, digits):
        values = [row.get(f"{prefix}_{k}s", "") for k in ("0_5", "1_0", "1_5")]
        return " / ".join(f"{float(v) * scale:.{digits}f}" for v in values if v != "")
    parts = [f"{float(row['wall_per_simulated_second']):.1f} s per simulated s"]
    if row.get("wall_runs"):
        parts.append("runs " + ", ".join(f"{float(w):.1f}" for w in row["wall_runs"].split(";")) + " s")
    if row.get("bytes_per_particle"):
        parts.append(f"{float(row['bytes_per_particle']):.0f} B/particle")
    shares = [(n, row.get(f"{n}_share", "")) for n in ("pressure", "forces", "neighbor_search", "output")]
    parts.append("phases " + ", ".join(f"{n} {100 * float(v):.0f} %" for n, v in shares if v != ""))
    if series("compression", 100, 3):
        parts.append(f"compression {series('compression', 100, 3)} %")
    if series("median_density", 100, 3):
        parts.append(f"median rho/rho0 - 1 {series('median_density', 100, 3)} %")
    if series("front_x", 1, 2):
        parts.append(f"front x {series('front_x', 1, 2)} m")
    if row.get("top_z_1_5s"):
        parts.append(f"top z at 1.5 s {float(row['top_z_1_5s']):.2f} m")
    return "; ".join(parts)


def markdown_table(rows, header_line):
    header = ["case", "solver", "dx [m]", "fluid", "steps", "wall [s]", "M updates/s", "error", "mean ρ err",
              "status"]
    lines = [header_line, "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        errors = []
        for name in CASES[row["case"]]["plots"] if row.get("status", "").startswith("ok") else []:
            if name == "mean_density_error" or row["case"].startswith("speed"):
                continue
            if row.get(name, "") != "":
                short = {"floor_pressure_error": "floor p", "front_rms_error_Z": "front RMS Z",
                         "height_rms_mean_m": "H1-4 RMS", "p1_peak_error": "P1 peak",
                         "p1_patch_peak_error": "P1 patch peak",
                         "draft_error": "draft", "draft_error_by_volume": "by volume", "wave_height_error": "wave H", "roll_rms_deg": "roll RMS",
                         "wave_decay_per_m": "H decay", "wave_decay_over_viscous": "vs viscous"}[name]
                if name == "height_rms_mean_m":
                    errors.append(f"{short} {float(row[name]):.3f} m")
                elif name == "roll_rms_deg":
                    errors.append(f"{short} {float(row[name]):.2f} deg")
                elif name == "wave_decay_per_m":
                    errors.append(f"{short} {float(row[name]):.3f} /m")
                elif name == "wave_decay_over_viscous":
                    errors.append(f"{short} {float(row[name]):.1f}x")
                elif name == "front_rms_error_Z":
                    errors.append(f"{short} {float(row[name]):.3f}")
                else:
                    errors.append(f"{short} {100 * float(row[name]):.3g} %")
        if row["case"].startswith("speed") and row.get("status", "").startswith("ok"):
            errors = [speed_summary(row)]
        ups = row.get("particle_updates_per_second", "")
        lines.append("| " + " | ".join([
            row["case"], row["solver"], f"{float(row['dx']):.4f}", row.get("fluid_particles", "") or "–",
            row.get("steps", "") or "–", fmt(row, "wall_seconds", digits=4),
            f"{float(ups) / 1e6:.3g}" if ups else "–", ", ".join(errors) or "–",
            fmt(row, "mean_density_error", 100, 2, " %"), row.get("status", ""),
        ]) + " |")
    return "\n".join(lines)


def plot_case(case, rows, png):
    """Error against wall time, log-log, one line per solver, points labelled with dx: one panel per metric."""
    import vtk

    metrics = CASES[case]["plots"]
    width, height = 900 * len(metrics), 650
    view = vtk.vtkContextView()
    window = view.GetRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    view.GetRenderer().SetBackground(1, 1, 1)
    matrix = vtk.vtkChartMatrix()
    matrix.SetSize(vtk.vtkVector2i(len(metrics), 1))
    matrix.SetGutter(vtk.vtkVector2f(70, 70))
    matrix.SetBorders(80, 70, 30, 60)
    view.GetScene().AddItem(matrix)
    labels = []  # (chart, x, y, text, colour)
    keep = []  # VTK tables must outlive the render
    for k, metric in enumerate(metrics):
        chart = matrix.GetChart(vtk.vtkVector2i(k, 0))
        chart.SetTitle(f"{case}: {CASES[case]['labels'][metric]}")
        chart.GetTitleProperties().SetFontSize(15)
        chart.SetShowLegend(True)
        chart.GetLegend().SetHorizontalAlignment(vtk.vtkChartLegend.RIGHT)
        chart.GetLegend().SetVerticalAlignment(vtk.vtkChartLegend.TOP)
        chart.GetLegend().GetLabelProperties().SetFontSize(14)
        xs, ys = [], []
        for solver in SOLVERS:
            points = [(float(r["wall_seconds"]), float(r[metric]), float(r["dx"])) for r in rows
                      if r["solver"] == solver and r.get("wall_seconds", "") and r.get(metric, "")
                      and float(r[metric]) > 0 and float(r["wall_seconds"]) > 0 and r["status"].startswith("ok")]
            if not points:
                continue
            points.sort(key=lambda point: -point[2])  # coarse to fine
            table = vtk.vtkTable()
            x = vtk.vtkDoubleArray()
            x.SetName("wall time [s]")
            y = vtk.vtkDoubleArray()
            y.SetName(solver)
            for wall, err, dx in points:
                x.InsertNextValue(wall)
                y.InsertNextValue(err)
                xs.append(wall)
                ys.append(err)
                labels.append((chart, wall, err, f"{dx:.4g}", COLOURS[solver]))
            table.AddColumn(x)
            table.AddColumn(y)
            keep.append(table)
            plot = chart.AddPlot(vtk.vtkChart.LINE if len(points) > 1 else vtk.vtkChart.POINTS)
            plot.SetInputData(table, 0, 1)
            plot.SetColor(*COLOURS[solver], 255)
            plot.SetWidth(2.0)
            plot.SetMarkerStyle(vtk.vtkPlotPoints.CIRCLE)
            plot.SetMarkerSize(9)
        for axis_id, values, name, top in ((vtk.vtkAxis.BOTTOM, xs, "wall time [s]", 0.25),
                                           (vtk.vtkAxis.LEFT, ys, CASES[case]["labels"][metric].split(" (")[0], 0.6)):
            axis = chart.GetAxis(axis_id)
            axis.SetTitle(name)
            axis.GetTitleProperties().SetFontSize(14)
            axis.GetLabelProperties().SetFontSize(13)
            axis.SetLogScale(True)
            if values:
                low, high = min(values), max(values)
                if high <= low * 1.0001:
                    low, high = low / 2, high * 2
                span = high / low  # room for the dx labels, and above the points for the legend
                axis.SetBehavior(vtk.vtkAxis.FIXED)
                axis.SetUnscaledRange(low / span ** 0.1, high * span ** top)
        failed = [f"{r['solver']} dx {float(r['dx']):.4g}" for r in rows if not r["status"].startswith("ok")]
        if not xs:
            chart.SetTitle(f"{case}: {CASES[case]['labels'][metric]}: no successful run")
        elif failed:
            chart.SetTitle(chart.GetTitle() + "\nfailed (not shown): " + ", ".join(failed))

    # dx labels beside the points, drawn after the charts have laid out their axes.
    class Labels:
        def Initialize(self, item):
            return True

        def Paint(self, item, painter):
            text = painter.GetTextProp()
            text.SetFontSize(13)
            text.SetJustificationToLeft()
            text.SetVerticalJustificationToBottom()
            for chart, wx, wy, label, colour in labels:
                ax, ay = chart.GetAxis(vtk.vtkAxis.BOTTOM), chart.GetAxis(vtk.vtkAxis.LEFT)

                def pixel(axis, value, coordinate):
                    p1, p2 = axis.GetPoint1(), axis.GetPoint2()
                    lo, hi = axis.GetMinimum(), axis.GetMaximum()  # log10 values when the log scale is active
                    v = math.log10(value) if axis.GetLogScaleActive() else value
                    return p1[coordinate] + (v - lo) / (hi - lo) * (p2[coordinate] - p1[coordinate])

                text.SetColor(*(c / 255 for c in colour))
                painter.DrawString(pixel(ax, wx, 0) + 6, pixel(ay, wy, 1) + 4, f"dx {label}")
            return True

    item = vtk.vtkPythonItem()
    painter_object = Labels()
    item.SetPythonObject(painter_object)
    view.GetScene().AddItem(item)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(str(png))
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def plot_all(out_dir):
    rows = read_csv(out_dir / CSV_NAME)
    for case in CASES:
        case_rows = [r for r in rows if r["case"] == case]
        if case_rows:
            png = out_dir / f"{case}.png"
            plot_case(case, case_rows, png)
            print(f"bench: wrote {png}", file=sys.stderr)


def make_plots(out_dir):
    """PNGs in a child process (under xvfb-run when there is no display), so a
    missing VTK or display costs the plots only."""
    command = [sys.executable, str(pathlib.Path(__file__).resolve()), "--plot-only", "--out", str(out_dir)]
    if not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        command = ["xvfb-run", "-a"] + command
    try:
        code = subprocess.run(command + ["--in-plot-child"], timeout=300).returncode
    except subprocess.TimeoutExpired:
        code = "timeout"
    if code != 0:
        print(f"bench: plotting failed ({code}); the CSV and the table are written. PNGs need python3-vtk9 "
              "(and xvfb-run without a display)", file=sys.stderr)


def estimate(plan, build, threads, quick_csv, out_dir):
    """Estimates the planned runs without running them: fluid particles from a
    one-step run, steps from the quick set's finest run of the same case and
    solver (steps scale with end time / dx), and wall time at each solver's
    particle-updates per second over the whole quick set (DFSPH's include its
    iterations). Timings, and so this, hold only for the load the quick set saw."""
    quick = [r for r in read_csv(quick_csv) if r.get("wall_seconds", "") and r["status"].startswith("ok")]
    rate = {}
    for solver in SOLVERS:
        mine = [r for r in quick if r["solver"] == solver]
        wall = sum(float(r["wall_seconds"]) for r in mine)
        if wall > 0:
            rate[solver] = sum(float(r["fluid_particles"]) * float(r["steps"]) for r in mine) / wall
    total, updates = 0.0, {}
    scratch = out_dir / "estimate"
    for case, solver, dx, end, _ in plan:
        known = [r for r in quick if r["case"] == case and r["solver"] == solver]
        if not known or solver not in rate:
            print(f"{case} {solver} dx {dx:.4g}: no quick run to scale from")
            continue
        ref = min(known, key=lambda r: float(r["dx"]))
        folder = scratch / case / f"{solver}-dx{dx:.5f}"
        folder.mkdir(parents=True, exist_ok=True)
        subprocess.run([str(build / "scenes" / CASES[case]["scene"]), "--solver", solver, "--dx", repr(dx),
                        "--max-steps", "1", "--threads", str(threads), "--fps", "0.001", "--out", str(folder),
                        "--overwrite"] + CASES[case].get("flags", []),
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        particles = json.loads((folder / "run.json").read_text())["particles"]["fluid"]
        steps = float(ref["steps"]) * (end / float(ref["simulated_time"])) * (float(ref["dx"]) / dx)
        wall = particles * steps / rate[solver]
        updates[solver] = updates.get(solver, 0.0) + particles * steps
        total += wall
        print(f"{case} {solver} dx {dx:.4g}: {particles} particles, ~{steps:.0f} steps, ~{wall:.0f} s", flush=True)
    shutil.rmtree(scratch, ignore_errors=True)
    for solver, u in updates.items():
        print(f"{solver}: {u / 1e6:.0f} M particle-updates at the quick set's {rate[solver] / 1e6:.3g} M/s: "
              f"~{u / rate[solver] / 60:.1f} min")
    print(f"estimated total: {total / 60:.1f} min (plus start-up and plotting)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sets = parser.add_mutually_exclusive_group()
    sets.add_argument("--quick", action="store_true", help="coarser resolutions and shorter end times (minutes)")
    sets.add_argument("--full", action="store_true", help="the finer resolutions (SPHERIC to 0.55/30; hours)")
    parser.add_argument("--cases", nargs="+", choices=list(CASES), default=list(CASES))
    parser.add_argument("--solvers", nargs="+", choices=SOLVERS, default=SOLVERS)
    parser.add_argument("--dx", type=float, nargs="+", help="resolutions instead of the set's, for every case chosen")
    parser.add_argument("--end-time", type=float, help="end time [s] instead of the set's, for every case chosen")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--build", default=os.environ.get("SPH_BUILD_DIR", "build"))
    parser.add_argument("--out", help="output folder (default results/bench, results/bench/quick with --quick)")
    parser.add_argument("--timeout", type=float, help="seconds after which one run is stopped and recorded as failed")
    parser.add_argument("--dry-run", action="store_true", help="list the runs only")
    parser.add_argument("--estimate", metavar="QUICK_CSV",
                        help="estimate the planned runs' wall times from a quick set's CSV (steps and throughput)")
    parser.add_argument("--plot-only", action="store_true", help="redraw PNGs and table from the CSV in --out")
    parser.add_argument("--in-plot-child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    set_name = ("quick" if args.quick else "full" if args.full else "default") + (" (with --dx/--end-time)" if args.dx or args.end_time else "")
    out_dir = pathlib.Path(args.out or ("results/bench/quick" if args.quick else
                                        "results/bench/full" if args.full else "results/bench"))

    if args.plot_only:
        if args.in_plot_child:
            plot_all(out_dir)
        else:
            make_plots(out_dir)
            rows = read_csv(out_dir / CSV_NAME)
            print(markdown_table(rows, f"(table from {out_dir / CSV_NAME})"))
        return

    plan = []
    for case in args.cases:
        c = CASES[case]
        end = args.end_time or (c["quick_end"] if args.quick else c["end"])
        for dx in args.dx or (c["quick_dx"] if args.quick else c.get("full_dx", c["dx"]) if args.full else c["dx"]):
            for solver in args.solvers:
                if solver in c.get("solvers", SOLVERS):
                    plan.append((case, solver, dx, end, c["fps"]))
    if args.dry_run:
        for case, solver, dx, end, _ in plan:
            print(f"{case} --solver {solver} --dx {dx:.6g} --end-time {end:g}")
        return
    build = pathlib.Path(args.build)
    for case in args.cases:
        if not (build / "scenes" / CASES[case]["scene"]).exists():
            sys.exit(f"bench: {build / 'scenes' / CASES[case]['scene']} is not built; run tools/dev build first")
    if args.estimate:
        estimate(plan, build, args.threads, pathlib.Path(args.estimate), out_dir)
        return
    out_dir.mkdir(parents=True, exist_ok=True)
    print(f"bench: {set_name} set, {len(plan)} runs, --threads {args.threads}, into {out_dir}", file=sys.stderr)
    rows = []
    start = time.monotonic()
    for k, (case, solver, dx, end, fps) in enumerate(plan, 1):
        repeats = CASES[case].get("quick_repeats" if args.quick else "repeats", 1)
        runs = [run_one(build / "scenes" / CASES[case]["scene"], case, solver, dx, end, fps, args.threads, out_dir,
                        args.timeout, repeat) for repeat in range(repeats)]
        row = median_run(runs)
        rows.append(row)
        write_csv(out_dir / CSV_NAME, rows)
        metrics = " ".join(f"{m} {row[m]}" for m in CASES[case]["plots"] if row.get(m, ""))
        elapsed = time.monotonic() - start
        print(f"[{k:2d}/{len(plan)}] {case} {solver} dx {dx:.4g}: {row.get('fluid_particles', '?')} particles, "
              f"{row.get('steps', '?')} steps, wall {row.get('wall_seconds') or row['process_seconds']} s; "
              f"{metrics or '-'}; {row['status']} (elapsed {elapsed / 60:.1f} min)", file=sys.stderr, flush=True)
    total = time.monotonic() - start
    make_plots(out_dir)
    table = markdown_table(rows, machine_line(args.threads, set_name, total))
    (out_dir / MD_NAME).write_text(table + "\n")
    print(table)
    print(f"bench: wrote {out_dir / CSV_NAME}, {out_dir / MD_NAME} and one PNG per case", file=sys.stderr)


if __name__ == "__main__":
    main()
