#!/usr/bin/env python3
"""Random sweep of scene flags within their documented ranges.

Runs the scene executables with random combinations of flags (fixed seed:
the same combinations every time), each to a short simulated time at a
coarse resolution, and records how each run ended:

  held     exit 0
  refused  exit 2 with one line "<scene>: error: ..." naming the flag
  stopped  exit 3 with one line "<scene>: blow-up at step ...": the guard's diagnosis

plus run.json's worst density error and, from bodies.csv, the fastest body.
Anything else (another exit code, a signal, a hang past --timeout, a
refusal or diagnosis that is not one line, a held run whose run.json holds a
non-finite number) is a failure of the program, reported as `BAD`.

  tools/stress_sweep.py --build-dir build            # 20 combinations, Markdown table
  tools/stress_sweep.py --build-dir build --count 4 --check   # exit 1 on any BAD (the ctest)
"""

import argparse
import csv
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

COLUMN = 0.05715  # dam-break's column width a [m]


def log_uniform(rng, low, high):
    return math.exp(rng.uniform(math.log(low), math.log(high)))


def common_flags(rng):
    """Flags every scene has, within the ranges --help documents."""
    solver = rng.choice(["wcsph", "wcsph", "dfsph", "classic"])
    flags = ["--solver", solver, "--threads", "1"]
    if rng.random() < 0.6:
        flags += ["--target-density-error", f"{log_uniform(rng, 0.005, 0.2):.4g}"]
    if rng.random() < 0.5:
        flags += ["--cfl", f"{rng.uniform(0.1, 1.0):.3g}"]
    if rng.random() < 0.2:
        flags += ["--viscosity", f"{log_uniform(rng, 1e-6, 1e-2):.3g}"]
    if solver == "wcsph" and rng.random() < 0.15:
        flags += ["--sound-speed", f"{rng.uniform(5, 60):.3g}"]
    return flags


def scene_flags(rng, scene):
    if scene == "hydrostatic-tank":
        return ["--dx", f"{rng.uniform(0.04, 0.08):.3g}", "--end-time", f"{rng.uniform(0.3, 1.0):.2g}",
                "--alpha", f"{rng.uniform(0, 2):.2g}"]
    if scene == "dam-break":
        return ["--dx", f"{COLUMN / rng.choice([4, 5, 6, 8]):.5g}", "--end-time", f"{rng.uniform(0.08, 0.2):.2g}",
                "--alpha", f"{rng.uniform(0, 2):.2g}"]
    if scene == "dam-break-on-obstacle":
        flags = ["--dx", f"{rng.uniform(0.06, 0.09):.3g}", "--end-time", f"{rng.uniform(0.2, 0.5):.2g}",
                 "--alpha", f"{rng.uniform(0, 2):.2g}"]
        if rng.random() < 0.6:
            flags += ["--obstacle", "dynamic", "--obstacle-density", f"{log_uniform(rng, 100, 8000):.4g}"]
        return flags
    if scene == "floating-box":
        dx = rng.uniform(0.05, 0.08)
        flags = ["--dx", f"{dx:.3g}", "--end-time", f"{rng.uniform(0.2, 0.6):.2g}", "--tank", "0.8", "0.8", "1.2",
                 "--water-depth", f"{rng.uniform(0.25, 0.5):.2g}", "--box-size", "0.2", "0.2", "0.2",
                 "--box-density", f"{log_uniform(rng, 100, 8000):.4g}", "--alpha", f"{rng.uniform(0, 2):.2g}",
                 "--tilt", f"{rng.uniform(-90, 90):.3g}", "--boxes", str(rng.choice([1, 1, 2, 3])), "--body-rate", "100"]
        if rng.random() < 0.5:
            flags += ["--box-z", f"{rng.uniform(0.2, 1.05):.3g}"]
        if rng.random() < 0.5:
            flags += ["--box-velocity", f"{rng.uniform(-10, 10):.3g}", f"{rng.uniform(-3, 3):.3g}",
                      f"{rng.uniform(-3, 3):.3g}"]
        return flags
    raise ValueError(scene)


def combinations(seed, count):
    rng = random.Random(seed)
    scenes = ["hydrostatic-tank", "dam-break", "dam-break-on-obstacle", "floating-box"]
    for k in range(count):
        scene = scenes[k % len(scenes)] if k < len(scenes) else rng.choice(scenes)
        yield scene, scene_flags(rng, scene) + common_flags(rng)


def fastest_body(folder):
    path = os.path.join(folder, "bodies.csv")
    if not os.path.exists(path):
        return None
    best = 0.0
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        bodies = sorted({c.split("_")[1] for c in reader.fieldnames or [] if c.startswith("vx_")})
        for row in reader:
            for b in bodies:
                v = math.sqrt(sum(float(row[f"{c}_{b}_m_s"]) ** 2 for c in ("vx", "vy", "vz")))
                best = max(best, v)
    return best


def run_one(build_dir, scene, flags, timeout, work):
    out = os.path.join(work, "run")
    shutil.rmtree(out, ignore_errors=True)
    command = [os.path.join(build_dir, "scenes", scene)] + flags + ["--fps", "5", "--out", out]
    result = {"scene": scene, "flags": " ".join(flags), "density": None, "body": None, "note": ""}
    try:
        proc = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        result.update(outcome="BAD", note=f"hung: no exit within {timeout} s")
        return result
    errors = [line for line in proc.stderr.splitlines() if f"{scene}: error:" in line]
    blowups = [line for line in (proc.stderr + proc.stdout).splitlines() if f"{scene}: blow-up at step" in line]
    code = proc.returncode
    if code == 0:
        result["outcome"] = "held"
    elif code == 2 and len(errors) == 1 and "--" in errors[0]:
        result.update(outcome="refused", note=errors[0])
    elif code == 3 and len(blowups) == 1:
        result.update(outcome="stopped", note=blowups[0])
    else:
        last = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
        what = f"signal {-code}" if code < 0 else f"exit {code}"
        result.update(outcome="BAD", note=f"{what}: {last}")
        return result
    summary = os.path.join(out, "run.json")
    if code in (0, 3) and os.path.exists(summary):
        with open(summary) as f:
            data = json.load(f)
        result["density"] = data["density_error"]["max"]
        result["mean_density"] = data["density_error"]["max_of_mean"]
        if code == 0 and not all(math.isfinite(x) for x in (result["density"], result["mean_density"])):
            result.update(outcome="BAD", note="held with a non-finite density error")
        result["body"] = fastest_body(out)
        if result["body"] is not None and not math.isfinite(result["body"]):
            result.update(outcome="BAD", note="a body's speed is not finite")
    elif code == 0:
        result.update(outcome="BAD", note="held without run.json")
    return result


def fmt(value, pattern):
    return "" if value is None else pattern % value


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", required=True, help="build folder holding scenes/<scene>")
    parser.add_argument("--count", type=int, default=20, help="combinations (default 20)")
    parser.add_argument("--seed", type=int, default=2024, help="random seed (default 2024)")
    parser.add_argument("--timeout", type=float, default=300, help="seconds per run before it counts as hung")
    parser.add_argument("--check", action="store_true", help="exit 1 if any run is BAD")
    args = parser.parse_args()

    rows = []
    with tempfile.TemporaryDirectory(prefix="stress-sweep-") as work:
        for k, (scene, flags) in enumerate(combinations(args.seed, args.count)):
            r = run_one(args.build_dir, scene, flags, args.timeout, work)
            rows.append(r)
            print(f"[{k + 1}/{args.count}] {r['outcome']}: {scene} {r['flags']}", file=sys.stderr, flush=True)

    print("| # | scene | flags | outcome | max density error | worst mean | fastest body [m/s] | diagnosis |")
    print("|---|-------|-------|---------|-------------------|------------|--------------------|-----------|")
    for k, r in enumerate(rows):
        note = r["note"].replace("|", "/")
        print(f"| {k + 1} | {r['scene']} | `{r['flags']}` | {r['outcome']} | {fmt(r['density'], '%.4f')} | "
              f"{fmt(r.get('mean_density'), '%.4f')} | {fmt(r['body'], '%.3f')} | {note} |")
    counts = {o: sum(r["outcome"] == o for r in rows) for o in ("held", "refused", "stopped", "BAD")}
    print()
    print(", ".join(f"{o}: {n}" for o, n in counts.items()))
    return 1 if args.check and counts["BAD"] else 0


if __name__ == "__main__":
    sys.exit(main())
