#!/usr/bin/env python3
"""Runs dam-break-on-obstacle (SPHERIC Test 2) with each solver at two
resolutions, one after the other on this machine, and prints a Markdown table:
wall time per simulated second, density errors, DFSPH iterations per step,
and the probe errors against the MARIN measurements.

usage: tools/compare_solvers.py [--end-time 2] [--dx 0.055 0.0366667] [--threads 2]
       [--solvers wcsph dfsph classic] [--build build] [--out results/compare-solvers]
The scene must be built (tools/dev build).
"""
import argparse
import json
import pathlib
import subprocess
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--end-time", type=float, default=2.0)
    parser.add_argument("--dx", type=float, nargs="+", default=[0.55 / 10, 0.55 / 15])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--solvers", nargs="+", default=["wcsph", "dfsph", "classic"])
    parser.add_argument("--build", default="build")
    parser.add_argument("--out", default="results/compare-solvers")
    args = parser.parse_args()
    scene = pathlib.Path(args.build) / "scenes" / "dam-break-on-obstacle"
    if not scene.exists():
        sys.exit(f"compare_solvers: {scene} is not built; run tools/dev build first")
    rows = []
    for dx in args.dx:
        for solver in args.solvers:
            out = pathlib.Path(args.out) / f"{solver}-dx{dx:.4f}"
            command = [str(scene), "--solver", solver, "--dx", str(dx), "--end-time", str(args.end_time),
                       "--threads", str(args.threads), "--fps", "5", "--out", str(out), "--overwrite"]
            print("running:", " ".join(command), file=sys.stderr, flush=True)
            subprocess.run(command, check=False, stdout=subprocess.DEVNULL)
            run = json.loads((out / "run.json").read_text())
            v = run.get("validation", {})
            heights = v.get("height_rms_error_0_2s", {})
            p1 = v.get("P1", {})
            d = run.get("pressure_iterations", {})
            rows.append([
                solver, f"{dx:.4f}", str(run["particles"]["fluid"]), str(run["steps"]),
                f"{run['wall_seconds'] / max(run['simulated_time'], 1e-12):.1f}",
                f"{100 * run['density_error']['mean']:.3f}", f"{100 * run['density_error']['max']:.2f}",
                f"{d['density_iterations']['mean']:.1f} / {d['divergence_iterations']['mean']:.1f}" if d else "–",
                " ".join(f"{k} {heights[k]:.3f}" for k in sorted(heights)),
                f"{p1.get('impact_time_error_s', float('nan')) * 1000:+.0f} ms, peak {p1.get('simulated_peak_pa', 0) / 1000:.1f} kPa"
                if p1 else "–",
                "failed: " + run["failure"]["check"] if "failure" in run else "",
            ])
    header = ["solver", "dx [m]", "fluid", "steps", "wall s per sim s", "mean ρ err %", "max ρ err %",
              "iterations (density / divergence)", "height RMS 0–2 s [m]", "P1 impact, peak (10.6 kPa measured)", "stopped"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for row in rows:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
