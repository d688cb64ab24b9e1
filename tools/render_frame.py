#!/usr/bin/env python3
"""Renders one particle frame (.vtp) to a PNG, headless, coloured by a point
array: a quick look at a result without opening ParaView.

usage: tools/render_frame.py FRAME.vtp OUT.png [--array pressure] [--view side|top|iso]
                             [--range LOW HIGH] [--boundary boundary.vtp] [--bodies bodies_NNNNNN.vtp]
Needs Debian's python3-vtk9 and python3-numpy (and xvfb-run when there is no
display): run it with /usr/bin/python3 where another python3 comes first on
the PATH. A vector array (velocity) is coloured by its magnitude; the colour
range is the array's 1st to 99th percentile unless --range is given (a few
impact particles would otherwise turn the rest blue), blue for low, red for
high. A wrong file or array name is one line and exit 2.
"""
import argparse
import sys

try:
    import numpy
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as missing:
    sys.exit(f"render_frame: {missing} (Debian: python3-vtk9, python3-numpy; run with /usr/bin/python3)")


def fail(message):
    print(f"render_frame: {message}", file=sys.stderr)
    sys.exit(2)


def read_polydata(path):
    # .pvtp: the index of a frame written in pieces by MPI ranks.
    reader = vtk.vtkXMLPPolyDataReader() if path.endswith(".pvtp") else vtk.vtkXMLPolyDataReader()
    if not reader.CanReadFile(path):
        fail(f"cannot read '{path}' as a VTK PolyData (.vtp or .pvtp) file")
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def colour_values(data, name):
    """The array's values per point: the magnitude for a vector array."""
    array = data.GetPointData().GetArray(name)
    if array is None:
        names = [data.GetPointData().GetArrayName(k) for k in range(data.GetPointData().GetNumberOfArrays())]
        fail(f"no point array '{name}' in the frame; it has: {', '.join(names)}")
    values = vtk_to_numpy(array).astype(float)
    if values.ndim == 2:
        values = numpy.linalg.norm(values, axis=1)
    return values


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("frame")
    parser.add_argument("png")
    parser.add_argument("--array", default="pressure")
    parser.add_argument("--view", default="iso", choices=["side", "top", "iso"])
    parser.add_argument("--range", nargs=2, type=float, metavar=("LOW", "HIGH"), help="colour range")
    parser.add_argument("--boundary", help="boundary.vtp to draw in grey")
    parser.add_argument("--bodies", help="bodies_NNNNNN.vtp (rigid-body surfaces) to draw in orange")
    args = parser.parse_args()

    data = read_polydata(args.frame)
    values = colour_values(data, args.array)
    low, high = args.range if args.range else numpy.percentile(values, [1, 99]) if values.size else (0, 1)
    if high <= low:
        high = low + 1e-12
    colours = vtk.vtkDoubleArray()
    colours.SetName(args.array + (" magnitude" if data.GetPointData().GetArray(args.array).GetNumberOfComponents() > 1
                                  else ""))
    for v in values:
        colours.InsertNextValue(v)
    data.GetPointData().AddArray(colours)
    data.GetPointData().SetActiveScalars(colours.GetName())
    table = vtk.vtkLookupTable()
    table.SetHueRange(0.667, 0.0)  # blue (low) to red (high)
    table.SetTableRange(low, high)
    table.Build()

    mapper = vtk.vtkPointGaussianMapper()
    mapper.SetInputData(data)
    mapper.SetLookupTable(table)
    mapper.SetScalarRange(low, high)
    mapper.EmissiveOff()
    bounds = data.GetBounds()
    extent = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    mapper.SetScaleFactor(extent / 300.0)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)

    renderer = vtk.vtkRenderer()
    renderer.AddActor(actor)
    if args.boundary:
        wallMapper = vtk.vtkPointGaussianMapper()
        wallMapper.SetInputData(read_polydata(args.boundary))
        wallMapper.ScalarVisibilityOff()
        wallMapper.SetScaleFactor(extent / 600.0)
        wallActor = vtk.vtkActor()
        wallActor.SetMapper(wallMapper)
        wallActor.GetProperty().SetColor(0.6, 0.6, 0.6)
        wallActor.GetProperty().SetOpacity(0.3)
        renderer.AddActor(wallActor)
    if args.bodies:
        bodyMapper = vtk.vtkPolyDataMapper()
        bodyMapper.SetInputData(read_polydata(args.bodies))
        bodyMapper.ScalarVisibilityOff()
        bodyActor = vtk.vtkActor()
        bodyActor.SetMapper(bodyMapper)
        bodyActor.GetProperty().SetColor(0.95, 0.55, 0.1)
        renderer.AddActor(bodyActor)
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(table)
    bar.SetTitle(colours.GetName())
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(0, 0, 0)
        text.ShadowOff()
        text.ItalicOff()
    renderer.AddActor2D(bar)
    renderer.SetBackground(1, 1, 1)

    camera = renderer.GetActiveCamera()
    if args.view == "side":
        camera.SetPosition(0, -1, 0)
        camera.SetViewUp(0, 0, 1)
    elif args.view == "top":
        camera.SetPosition(0, 0, 1)
        camera.SetViewUp(0, 1, 0)
    else:
        camera.SetPosition(1, -1.5, 0.8)
        camera.SetViewUp(0, 0, 1)
    camera.SetFocalPoint(0, 0, 0)
    renderer.ResetCamera()

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(1000, 600)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(args.png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    main()
