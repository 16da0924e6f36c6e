"""The meshwire Python module against meshwire-cli on the same input: fields, several
features, snapping, and a plain VTK pipeline from vtkPLYReader to vtkXMLPolyDataWriter."""

import json
import os
import subprocess

import numpy as np
import pytest
import vtk

import meshwire


def test_filters_are_wrapped_vtk_classes():
    for name in ("vtkMeshWireMeshReader", "vtkMeshWireCurvatureFilter", "vtkMeshWireBlurFilter",
                 "vtkMeshWireCostFilter", "vtkMeshWireFeaturePathFilter", "vtkMeshWireSnapper"):
        cls = getattr(meshwire, name)
        assert cls().GetClassName() == name
    assert isinstance(meshwire.vtkMeshWireCostFilter(), vtk.vtkPolyDataAlgorithm)


@pytest.mark.parametrize("mesh", ["block", "molar"])
def test_fields_match_the_cli(cli, samples, mesh):
    path = samples[mesh]
    expected = cli("fields", path)
    data = meshwire.fields(path)
    arrays = meshwire.field_arrays(data)
    assert len(arrays["AC"]) == expected["vertices"]
    for name, key in (("AC", "ac"), ("BAC", "bac")):
        assert arrays[name].min() == pytest.approx(expected[key]["min"], abs=1e-6)
        assert arrays[name].max() == pytest.approx(expected[key]["max"], abs=1e-6)
        assert arrays[name].mean() == pytest.approx(expected[key]["mean"], rel=1e-5)
    assert int(arrays["FeatureMask"].sum()) == expected["feature_vertices"]
    # Options reach the filters: the circle kind differs from the default.
    circle = meshwire.field_arrays(meshwire.fields(path, curvature="circle"))
    assert circle["AC"].mean() == pytest.approx(cli("fields", path, "--curvature", "circle")["ac"]["mean"], rel=1e-5)


def test_several_features_match_the_cli(cli, samples):
    path = samples["molar"]
    n = cli("info", path)["vertices"]
    groups = [[0, n // 2], [n // 3, n // 4, n // 5], [7, n - 1]]
    args = []
    for g in groups:
        args += ["--seeds", ",".join(map(str, g))]
    expected = cli("trace", path, *args)["features"]
    features = meshwire.trace(meshwire.fields(path), groups)
    paths = meshwire.vertex_paths(features)
    assert len(paths) == len(groups)
    for got, want in zip(paths, expected):
        assert got == want["vertex_path"]
    # Lengths from the exported polylines' ArcLength-free geometry.
    for f, want in enumerate(expected):
        pts = np.array([features.GetPoint(i) for i in _cell_points(features, f, 0)])
        assert np.linalg.norm(np.diff(pts, axis=0), axis=1).sum() == pytest.approx(want["length"], rel=1e-9)


def _cell_points(data, feature, kind):
    fid = data.GetCellData().GetArray("FeatureId")
    kinds = data.GetCellData().GetArray("Kind")
    for c in range(data.GetNumberOfCells()):
        if fid.GetValue(c) == feature and kinds.GetValue(c) == kind:
            ids = data.GetCell(c).GetPointIds()
            return [ids.GetId(i) for i in range(ids.GetNumberOfIds())]
    raise AssertionError(f"no cell of kind {kind} for feature {feature}")


def test_smoothed_and_closed_features_match_the_cli(cli, samples):
    path = samples["block"]
    expected = cli("trace", path, "--seeds", "0,60,120", "--closed", "--smooth", "bspline")
    features = meshwire.trace(path, [0, 60, 120], closed=True, smooth="bspline")
    assert meshwire.vertex_paths(features)[0] == expected["vertex_path"]
    smoothed = np.array([features.GetPoint(i) for i in _cell_points(features, 0, 1)])
    assert len(smoothed) == expected["smoothed_points"]
    # The export's smoothed loop does not repeat its first sample; its length closes the loop.
    loop = np.vstack([smoothed, smoothed[:1]])
    assert np.linalg.norm(np.diff(loop, axis=0), axis=1).sum() == pytest.approx(
        expected["smoothed_length"], rel=1e-6)


@pytest.mark.parametrize("vertex", [3, 50, 200])
@pytest.mark.parametrize("strategy", ["adjacent", "hops"])
def test_snapping_matches_the_cli(cli, samples, vertex, strategy):
    path = samples["molar"]
    expected = cli("snap", path, "--vertex", vertex, "--strategy", strategy)
    end, trajectory = meshwire.snap(meshwire.fields(path), vertex, strategy=strategy)
    assert end == expected["end"]
    assert trajectory == expected["trajectory"]


def test_a_plain_vtk_pipeline_matches_the_cli(cli, samples, tmp_path):
    """PLY keeps the file's vertex order, so the filters' point ids are the CLI's file ids."""
    ply = tmp_path / "molar.ply"
    reader = meshwire.vtkMeshWireMeshReader()
    reader.SetFileName(str(samples["molar"]))
    writer = vtk.vtkPLYWriter()
    writer.SetInputConnection(reader.GetOutputPort())
    writer.SetFileName(str(ply))
    writer.Write()

    ply_reader = vtk.vtkPLYReader()
    ply_reader.SetFileName(str(ply))
    curvature = meshwire.vtkMeshWireCurvatureFilter()
    curvature.SetInputConnection(ply_reader.GetOutputPort())
    blur = meshwire.vtkMeshWireBlurFilter()
    blur.SetInputConnection(curvature.GetOutputPort())
    cost = meshwire.vtkMeshWireCostFilter()
    cost.SetInputConnection(blur.GetOutputPort())
    feature = meshwire.vtkMeshWireFeaturePathFilter()
    feature.SetInputConnection(cost.GetOutputPort())
    n = cli("info", samples["molar"])["vertices"]
    chosen = (10, n // 2, n - 20)
    seeds = vtk.vtkIdList()
    for s in chosen:
        seeds.InsertNextId(s)
    feature.SetSeeds(seeds)
    out = tmp_path / "feature.vtp"
    vtp = vtk.vtkXMLPolyDataWriter()
    vtp.SetInputConnection(feature.GetOutputPort())
    vtp.SetFileName(str(out))
    assert vtp.Write() == 1

    expected = cli("trace", ply, "--seeds", ",".join(map(str, chosen)))
    back = vtk.vtkXMLPolyDataReader()
    back.SetFileName(str(out))
    back.Update()
    got = meshwire.vertex_paths(back.GetOutput())[0]
    # Same fields and seeds: the same route, in the same file ids, and the same length.
    assert got[0] == chosen[0] and got[-1] == chosen[-1]
    assert got == expected["vertex_path"]
    pts = np.array([back.GetOutput().GetPoint(i) for i in _cell_points(back.GetOutput(), 0, 0)])
    assert np.linalg.norm(np.diff(pts, axis=0), axis=1).sum() == pytest.approx(expected["length"], rel=1e-6)
    # The measure command reads what the Python pipeline wrote.
    # Both refine by default (Kind 2), and measure reads the refined curve where there is one.
    measured = cli("measure", ply, out)["features"][0]
    assert measured["length"] == pytest.approx(expected["refined_length"], rel=1e-6)
    assert measured["seeds"] == 3


def test_the_module_is_the_one_built_here():
    expected = os.environ.get("MESHWIRE_EXPECT_MODULE_DIR")
    if expected:
        assert os.path.realpath(meshwire.__file__).startswith(os.path.realpath(expected))
