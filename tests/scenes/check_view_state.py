#!/usr/bin/env python3
"""usage: check_view_state.py RUN_FOLDER

Checks <run>/view.pvsm against the run it opens: well-formed XML; every file
it names exists; the fluid drawn as Point Gaussian at radius dx/2 (dx from
run.json); the pressure and velocity-magnitude colour ranges equal the lowest
1st and the highest 99th percentile over the frames fluid.pvd lists
(recomputed here from the frames with VTK); the camera looking at the
tank's centre; bodies.pvd and boundary.vtp shown when the run wrote them.
Exit 0 when all hold, 1 with the first that does not.
"""
import json
import pathlib
import sys
import xml.etree.ElementTree as ET

import numpy
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def values(proxy, name):
    prop = proxy.find(f"Property[@name='{name}']")
    if prop is None:
        fail(f"proxy {proxy.get('type')} {proxy.get('id')} has no {name}")
    return [e.get("value") for e in prop.findall("Element")] or [p.get("value") for p in prop.findall("Proxy")]


def frame_ranges(run):
    """Lowest 1st and highest 99th percentile of pressure and speed over the frames."""
    pvd = ET.parse(run / "fluid.pvd").getroot()
    p_low, p_high, s_low, s_high = [], [], [], []
    for dataset in pvd.iter("DataSet"):
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(str(run / dataset.get("file")))
        reader.Update()
        data = reader.GetOutput().GetPointData()
        pressure = vtk_to_numpy(data.GetArray("pressure")).astype(float)
        speed = numpy.linalg.norm(vtk_to_numpy(data.GetArray("velocity")).astype(float), axis=1)
        for v, low, high in ((pressure, p_low, p_high), (speed, s_low, s_high)):
            low.append(numpy.percentile(v, 1))
            high.append(numpy.percentile(v, 99))
    return (min(p_low), max(p_high)), (min(s_low), max(s_high))


def check_range(name, table, expected):
    points = [float(x) for x in values(table, "RGBPoints")]
    got = (points[0], points[-4])
    span = max(expected[1] - expected[0], 1e-12)
    # nearest rank (the run) against numpy's interpolated percentile: a few
    # per cent of the span apart at most
    if abs(got[0] - expected[0]) > 0.03 * span or abs(got[1] - expected[1]) > 0.03 * span:
        fail(f"{name} colour range {got} is not the frames' 1st-99th percentile range {expected}")
    if values(table, "AutomaticRescaleRangeMode") != ["-1"]:
        fail(f"{name} colour range would be rescaled by ParaView")
    return got


def main():
    run = pathlib.Path(sys.argv[1])
    try:
        state = ET.parse(run / "view.pvsm").getroot()
    except (OSError, ET.ParseError) as error:
        fail(f"view.pvsm: {error}")
    summary = json.loads((run / "run.json").read_text())
    proxies = {p.get("id"): p for p in state.iter("Proxy") if p.get("group")}
    named = {}
    for proxy in proxies.values():
        if proxy.get("group") == "sources":
            path = pathlib.Path(values(proxy, "FileName")[0])
            if not path.is_file():
                fail(f"view.pvsm names {path}, which does not exist")
            named[path.name] = proxy
    expected = {"fluid.pvd"} | ({"bodies.pvd"} if (run / "bodies.pvd").exists() else set()) | (
        {"boundary.vtp"} if (run / "boundary.vtp").exists() else set())
    if set(named) != expected:
        fail(f"view.pvsm opens {sorted(named)}, the run wrote {sorted(expected)}")
    fluid = [p for p in proxies.values() if p.get("group") == "representations" and
             p.find("Property[@name='Input']") is not None and values(p, "Input") == [named["fluid.pvd"].get("id")]]
    if len(fluid) != 1:
        fail("no single display of fluid.pvd")
    shown = fluid[0]
    if values(shown, "Representation") != ["Point Gaussian"]:
        fail(f"the fluid is drawn as {values(shown, 'Representation')}, not Point Gaussian")
    radius, dx = float(values(shown, "GaussianRadius")[0]), summary["parameters"]["dx"]
    if abs(radius - dx / 2) > 1e-6 * dx:
        fail(f"Gaussian radius {radius} is not dx/2 = {dx / 2}")
    if values(shown, "ColorArrayName")[-1] != "pressure":
        fail("the fluid is not coloured by pressure")
    tables = {c.get("name"): proxies[c.get("id")] for c in state.findall(".//ProxyCollection[@name='lookup_tables']/Item")}
    pressure_range, speed_range = frame_ranges(run)
    p = check_range("pressure", tables["pressure.PVLookupTable"], pressure_range)
    s = check_range("velocity", tables["velocity.PVLookupTable"], speed_range)
    view = next(p for p in proxies.values() if p.get("group") == "views")
    focal = numpy.array([float(x) for x in values(view, "CameraFocalPoint")])
    tank = run_tank(summary)
    if tank is not None and numpy.linalg.norm(focal - tank) > 1e-3:
        fail(f"the camera looks at {focal}, not the tank's centre {tank}")
    print(f"ok: {sorted(named)}, radius {radius:.4g} m = dx/2, pressure {p[0]:.4g}..{p[1]:.4g} Pa, "
          f"speed {s[0]:.3g}..{s[1]:.3g} m/s (frames' 1st-99th percentiles)")


def run_tank(summary):
    """The tank's centre from the scene's flags, where the scene has --tank."""
    tank = summary.get("settings", {}).get("values", {}).get("--tank")
    return None if not tank else numpy.array(tank, dtype=float) / 2


if __name__ == "__main__":
    main()
