#!/usr/bin/python3
"""The filters in a plain VTK pipeline: a PLY file through curvature, blur, costs and a
feature path between three seeds, written as VTP.

    /usr/bin/python3 examples/vtk_pipeline.py [MESH.ply] [OUT.vtp]

Without MESH.ply it writes one from the bundled synthetic molar.
"""
import os
import sys

import vtk

import meshwire

ply = sys.argv[1] if len(sys.argv) > 1 else "molar.ply"
out = sys.argv[2] if len(sys.argv) > 2 else "fissure.vtp"
if len(sys.argv) < 2:
    here = os.path.dirname(os.path.abspath(__file__))
    off = meshwire.vtkMeshWireMeshReader()
    off.SetFileName(next(p for p in (os.path.join(here, "..", "resources", "molar.off"),
                                     "/usr/share/meshwire/molar.off") if os.path.exists(p)))
    writer = vtk.vtkPLYWriter()
    writer.SetInputConnection(off.GetOutputPort())
    writer.SetFileName(ply)
    writer.Write()

reader = vtk.vtkPLYReader()
reader.SetFileName(ply)
triangles = vtk.vtkTriangleFilter()  # the filters take triangles only
triangles.SetInputConnection(reader.GetOutputPort())
curvature = meshwire.vtkMeshWireCurvatureFilter()
curvature.SetInputConnection(triangles.GetOutputPort())
blur = meshwire.vtkMeshWireBlurFilter()
blur.SetInputConnection(curvature.GetOutputPort())
cost = meshwire.vtkMeshWireCostFilter()
cost.SetInputConnection(blur.GetOutputPort())
path = meshwire.vtkMeshWireFeaturePathFilter()
path.SetInputConnection(cost.GetOutputPort())
path.SetSmoothMode(1)  # bspline
seeds = vtk.vtkIdList()
for vertex in (10, 400, 900):
    seeds.InsertNextId(vertex)
path.SetSeeds(seeds)
writer = vtk.vtkXMLPolyDataWriter()
writer.SetInputConnection(path.GetOutputPort())
writer.SetFileName(out)
writer.Write()
lines = path.GetOutput()
print(f"wrote {out}: {lines.GetNumberOfCells()} polylines, {lines.GetNumberOfPoints()} points")
