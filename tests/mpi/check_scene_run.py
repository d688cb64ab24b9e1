"""Compares a scene's run on one process with its run on N ranks (check_scene_run.sh)."""
import json
import re
import sys
from pathlib import Path

import numpy as np
from vtk import vtkXMLPPolyDataReader
from vtk.util.numpy_support import vtk_to_numpy

serial, ranks_dir, ranks, metric, tolerance = Path(sys.argv[1]), Path(sys.argv[2]), int(sys.argv[3]), sys.argv[4], float(sys.argv[5])
failures = []


def value(run, path):
    node = run["validation"]
    for key in path.split("."):
        node = node[key]
    return float(node)


one = json.loads((serial / "run.json").read_text())
many = json.loads((ranks_dir / "run.json").read_text())
a, b = value(one, metric), value(many, metric)
print(f"{metric}: {a:.6g} on 1 process, {b:.6g} on {ranks} ranks (difference {abs(a - b):.3g}, tolerance {tolerance:g})")
if not abs(a - b) <= tolerance:
    failures.append(f"{metric} differs by {abs(a - b):.3g}, more than {tolerance:g}")
if abs(one["simulated_time"] - many["simulated_time"]) > 1e-3 * one["simulated_time"]:
    failures.append(f"simulated time {one['simulated_time']} against {many['simulated_time']}")
parallel = many.get("parallel", {})
if parallel.get("ranks") != ranks or len(parallel.get("particles_per_rank", [])) != ranks:
    failures.append(f"run.json parallel block: {parallel}")
fluid = many["particles"]["fluid"]
pvd = (ranks_dir / "fluid.pvd").read_text()
frames = re.findall(r'file="([^"]+)"', pvd)
if not frames or not all(name.endswith(".pvtp") for name in frames):
    failures.append(f"fluid.pvd names {frames[:3]}..., not .pvtp files")
for name in frames:
    reader = vtkXMLPPolyDataReader()
    reader.SetFileName(str(ranks_dir / name))
    reader.Update()
    data = reader.GetOutput()
    ids = vtk_to_numpy(data.GetPointData().GetArray("id"))
    if len(np.unique(ids)) != len(ids) or data.GetNumberOfPoints() < fluid:
        failures.append(f"{name}: {data.GetNumberOfPoints()} points, {len(np.unique(ids))} distinct ids, "
                        f"the run has {fluid} fluid particles at its end")
print(f"{len(frames)} frames of {ranks} pieces each read back")
for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
