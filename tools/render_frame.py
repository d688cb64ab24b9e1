#!/usr/bin/env python3
"""Renders one particle frame (.vtp) to a PNG, headless, coloured by a point
array: a quick look at a result without opening ParaView.

usage: tools/render_frame.py FRAME.vtp OUT.png [--array pressure] [--view side|top|iso]
                             [--boundary boundary.vtp] [--bodies bodies_NNNNNN.vtp]
Needs Debian's python3-vtk9 (and xvfb-run when there is no display).
"""
import argparse

import vtk


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("frame")
    parser.add_argument("png")
    parser.add_argument("--array", default="pressure")
    parser.add_argument("--view", default="iso", choices=["side", "top", "iso"])
    parser.add_argument("--boundary", help="boundary.vtp to draw in grey")
    parser.add_argument("--bodies", help="bodies_NNNNNN.vtp (rigid-body surfaces) to draw in orange")
    args = parser.parse_args()

    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(args.frame)
    reader.Update()
    data = reader.GetOutput()
    data.GetPointData().SetActiveScalars(args.array)
    low, high = data.GetPointData().GetArray(args.array).GetRange()

    mapper = vtk.vtkPointGaussianMapper()
    mapper.SetInputData(data)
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
        walls = vtk.vtkXMLPolyDataReader()
        walls.SetFileName(args.boundary)
        walls.Update()
        wallMapper = vtk.vtkPointGaussianMapper()
        wallMapper.SetInputData(walls.GetOutput())
        wallMapper.ScalarVisibilityOff()
        wallMapper.SetScaleFactor(extent / 600.0)
        wallActor = vtk.vtkActor()
        wallActor.SetMapper(wallMapper)
        wallActor.GetProperty().SetColor(0.6, 0.6, 0.6)
        wallActor.GetProperty().SetOpacity(0.3)
        renderer.AddActor(wallActor)
    if args.bodies:
        bodies = vtk.vtkXMLPolyDataReader()
        bodies.SetFileName(args.bodies)
        bodies.Update()
        bodyMapper = vtk.vtkPolyDataMapper()
        bodyMapper.SetInputData(bodies.GetOutput())
        bodyMapper.ScalarVisibilityOff()
        bodyActor = vtk.vtkActor()
        bodyActor.SetMapper(bodyMapper)
        bodyActor.GetProperty().SetColor(0.95, 0.55, 0.1)
        renderer.AddActor(bodyActor)
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(mapper.GetLookupTable())
    bar.SetTitle(args.array)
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
