#!/usr/bin/env python3
"""Flow figures read from a run's particle frames, the same way for any code
that writes VTK PolyData frames with a density array (ours, SPlisHSPlasH's
VTK export): at each requested time, the frame nearest to it and
  density_error  the mean over particles of max(rho / rho0 - 1, 0),
  median_density the median over particles of rho / rho0 - 1: compression
                 alone does not see a fluid that has come apart (an
                 incompressible solve lets particles drift apart at zero
                 pressure); a coherent fluid's median is near 0, as only its
                 surface layer is short of neighbours,
  front_x        the largest x of any particle,
  top_z          the largest z of any particle.

usage: tools/frame_stats.py SERIES [--times 0.5 1.0 1.5] [--rest-density 1000]
       [--density-array density] [--json OUT]
SERIES is a .pvd file (or a run folder holding fluid.pvd), or a list of
frame files given as TIME=FILE. It prints one line per time and, with --json,
writes {"times": [...], "frame_times": [...], "density_error": [...],
"median_density": [...], "front_x": [...], "top_z": [...]}. Needs Debian's python3-vtk9 and numpy.
"""
import argparse
import json
import pathlib
import sys
import xml.etree.ElementTree as ElementTree


def series_frames(spec):
    """(time, path) of every frame of a .pvd, a run folder or TIME=FILE items."""
    if len(spec) == 1 and "=" not in spec[0]:
        path = pathlib.Path(spec[0])
        if path.is_dir():
            path = path / "fluid.pvd"
        root = ElementTree.parse(path).getroot()
        return [(float(d.get("timestep")), path.parent / d.get("file")) for d in root.iter("DataSet")]
    frames = []
    for item in spec:
        time, _, file = item.partition("=")
        frames.append((float(time), pathlib.Path(file)))
    return frames


def read_frame(path, density_array):
    import numpy
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    readers = {".vtp": vtk.vtkXMLPolyDataReader, ".pvtp": vtk.vtkXMLPPolyDataReader}  # .pvtp: a run on MPI ranks
    reader = readers.get(path.suffix, vtk.vtkPolyDataReader)()
    reader.SetFileName(str(path))
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(numpy.float64)
    density = data.GetPointData().GetArray(density_array)
    if density is None:
        sys.exit(f"frame_stats: {path} has no point array '{density_array}'")
    return points, vtk_to_numpy(density).astype(numpy.float64)


def figures(points, density, rest_density):
    """(mean compression, median rho / rho0 - 1, front x, top z) of one frame."""
    import numpy
    relative = density / rest_density - 1.0
    return (float(relative.clip(min=0.0).mean()), float(numpy.median(relative)), float(points[:, 0].max()),
            float(points[:, 2].max()))


def nearest_frame(frames, t, tolerance):
    """(time, path) of the frame nearest to t, or None beyond `tolerance` [s]."""
    time, path = min(frames, key=lambda f: abs(f[0] - t))
    return (time, path) if abs(time - t) <= tolerance else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("series", nargs="+")
    parser.add_argument("--times", type=float, nargs="+", default=[0.5, 1.0, 1.5])
    parser.add_argument("--rest-density", type=float, default=1000.0)
    parser.add_argument("--density-array", default="density")
    parser.add_argument("--json")
    args = parser.parse_args()
    frames = series_frames(args.series)
    if not frames:
        sys.exit("frame_stats: no frames")
    interval = min((b[0] - a[0] for a, b in zip(frames, frames[1:]) if b[0] > a[0]), default=float("inf"))
    out = {"times": [], "frame_times": [], "density_error": [], "median_density": [], "front_x": [], "top_z": []}
    for t in args.times:
        found = nearest_frame(frames, t, max(0.5 * interval, 0.01))
        if found is None:
            sys.exit(f"frame_stats: no frame near t = {t:g} s")
        time, path = found
        points, density = read_frame(path, args.density_array)
        error, median, front, top = figures(points, density, args.rest_density)
        for key, value in (("times", t), ("frame_times", time), ("density_error", error), ("median_density", median),
                           ("front_x", front), ("top_z", top)):
            out[key].append(value)
        print(f"t = {time:.4f} s: mean compression {100 * error:.4f} %, median rho/rho0 - 1 {100 * median:+.3f} %, "
              f"front x {front:.3f} m, "
              f"top z {top:.3f} m ({path.name}, {len(points)} particles)")
    if args.json:
        tmp = pathlib.Path(args.json + ".tmp")
        tmp.write_text(json.dumps(out, indent=1) + "\n")
        tmp.replace(args.json)


if __name__ == "__main__":
    main()
