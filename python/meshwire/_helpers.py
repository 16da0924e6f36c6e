"""Helpers over the vtkMeshWire* filters: fields as numpy arrays, tracing several features,
snapping, all in the file's vertex ids (the meshwire-cli contract)."""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from .meshwire_vtkfilters import (
    vtkMeshWireBlurFilter,
    vtkMeshWireCostFilter,
    vtkMeshWireCurvatureFilter,
    vtkMeshWireFeaturePathFilter,
    vtkMeshWireMeshReader,
    vtkMeshWireSnapper,
)

# Option names as meshwire-cli spells them, in the filters' enum order.
CURVATURE_KINDS = ("normal", "circle", "circle-paper", "mean", "gauss")
BLUR_MODES = ("normalized", "paper", "none")
COST_MODES = ("default", "paper", "length")
METHODS = ("scissors", "livewire", "livelane")
SMOOTH_MODES = ("none", "bspline", "seed-spline")
SNAP_STRATEGIES = ("adjacent", "euclidean", "hops")


def _index(names, value, option):
    if value not in names:
        raise ValueError(f"{option} must be one of {', '.join(names)}, not {value!r}")
    return names.index(value)


def _run(algorithm):
    """Updates a filter; VTK prints the filter's error, and an empty output raises here."""
    algorithm.Update()
    output = algorithm.GetOutput()
    if output is None or output.GetNumberOfPoints() == 0:
        raise RuntimeError(f"{algorithm.GetClassName()} produced no output (see VTK's error above)")
    return output


def read_mesh(path):
    """The mesh of any supported file (OFF, OBJ, PLY, STL, VTP, VTK) as meshwire-cli loads it:
    merged points, triangles and the point array FileId (the file's vertex index)."""
    reader = vtkMeshWireMeshReader()
    reader.SetFileName(str(path))
    reader.Update()
    output = reader.GetOutput()
    if output.GetNumberOfPoints() == 0:
        raise RuntimeError(f"{path}: could not be read (see VTK's error above)")
    result = vtkPolyData()
    result.ShallowCopy(output)
    return result


def _as_mesh(mesh):
    return read_mesh(mesh) if isinstance(mesh, (str, bytes)) or hasattr(mesh, "__fspath__") else mesh


def fields(mesh, curvature="normal", blur="normalized", blur_rings=1, sigma=None,
           weights=(0.43, 0.43, 0.14), threshold=0.75, cost="default", length_weight=None):
    """AC, BAC, FeatureMask (point arrays) and the wrapping weights, as `meshwire-cli fields`
    computes them; `mesh` is a path or a vtkPolyData. Returns the cost filter's output, which
    carries the field state that trace() and snap() reuse."""
    curvature_filter = vtkMeshWireCurvatureFilter()
    curvature_filter.SetInputData(_as_mesh(mesh))
    curvature_filter.SetCurvatureKind(_index(CURVATURE_KINDS, curvature, "curvature"))
    blur_filter = vtkMeshWireBlurFilter()
    blur_filter.SetInputConnection(curvature_filter.GetOutputPort())
    blur_filter.SetBlurMode(_index(BLUR_MODES, blur, "blur"))
    blur_filter.SetRings(blur_rings)
    if sigma is not None:
        blur_filter.UseTableSigmaOff()
        blur_filter.SetSigma(sigma)
    cost_filter = vtkMeshWireCostFilter()
    cost_filter.SetInputConnection(blur_filter.GetOutputPort())
    cost_filter.SetWz(weights[0])
    cost_filter.SetWd(weights[1])
    cost_filter.SetWg(weights[2])
    cost_filter.SetThreshold(threshold)
    cost_filter.SetCostMode(_index(COST_MODES, cost, "cost"))
    if length_weight is not None:
        cost_filter.UseModeLengthWeightOff()
        cost_filter.SetLengthWeight(length_weight)
    return _run(cost_filter)


def field_arrays(mesh):
    """The point arrays of a vtkPolyData as numpy arrays, by name (AC, BAC, FeatureMask,
    FileId, ...); the arrays share VTK's memory, so keep `mesh` alive while using them."""
    data = mesh.GetPointData()
    out = {}
    for i in range(data.GetNumberOfArrays()):
        array = data.GetArray(i)
        if array is not None and array.GetName():
            out[array.GetName()] = numpy_support.vtk_to_numpy(array)
    return out


def file_ids(mesh):
    """Per point of `mesh`, the file's vertex id (FileId), or the point ids when absent."""
    array = mesh.GetPointData().GetArray("FileId")
    if array is None:
        return np.arange(mesh.GetNumberOfPoints())
    return numpy_support.vtk_to_numpy(array)


def _point_of_file_id(mesh):
    ids = file_ids(mesh)
    lookup = {int(f): p for p, f in enumerate(ids)}

    def point(file_id):
        try:
            return lookup[int(file_id)]
        except KeyError:
            raise ValueError(f"vertex {file_id} is not in the mesh ({len(ids)} vertices)") from None

    return point


def trace(mesh, features, method="livewire", closed=False, smooth="none", sample_spacing=None,
          window_edges=8.0, window=None):
    """Traces each feature (a list of file vertex ids, seeds in order) on `mesh` (a path, a
    vtkPolyData, or the output of fields(), whose options are then used) and returns one
    vtkPolyData in the export layout, FeatureId numbering the features in order."""
    if isinstance(features, (list, tuple)) and features and not isinstance(features[0], (list, tuple)):
        features = [features]
    surface = _as_mesh(mesh)
    if surface.GetPointData().GetArray("AC") is None:
        surface = fields(surface)
    point = _point_of_file_id(surface)
    append = vtkAppendPolyData()
    parts = []
    for index, seeds in enumerate(features):
        path = vtkMeshWireFeaturePathFilter()
        path.SetInputData(surface)
        ids = vtkIdList()
        for seed in seeds:
            ids.InsertNextId(point(seed))
        path.SetSeeds(ids)
        path.SetMethod(_index(METHODS, method, "method"))
        path.SetClosed(bool(closed))
        path.SetSmoothMode(_index(SMOOTH_MODES, smooth, "smooth"))
        if sample_spacing:
            path.SetSampleSpacing(sample_spacing)
        path.SetWindowEdges(window_edges)
        if window is not None:
            path.UseAbsoluteWindowOn()
            path.SetWindow(window)
        part = vtkPolyData()
        part.DeepCopy(_run(path))
        feature_id = part.GetCellData().GetArray("FeatureId")
        for c in range(part.GetNumberOfCells()):
            feature_id.SetValue(c, index)
        parts.append(part)
        append.AddInputData(part)
    append.Update()
    result = vtkPolyData()
    result.ShallowCopy(append.GetOutput())
    if parts:
        # Field data (parameters, versions) as one feature's filter wrote it.
        result.GetFieldData().ShallowCopy(parts[0].GetFieldData())
    return result


def vertex_paths(features, kind=0):
    """Per feature (in FeatureId order), the MeshVertexId values along its polyline of `kind`
    (0 raw path: file vertex ids, first seed first)."""
    cells = features.GetCellData()
    feature_id = numpy_support.vtk_to_numpy(cells.GetArray("FeatureId"))
    kinds = numpy_support.vtk_to_numpy(cells.GetArray("Kind"))
    vertex = numpy_support.vtk_to_numpy(features.GetPointData().GetArray("MeshVertexId"))
    paths = {}
    for c in range(features.GetNumberOfCells()):
        if kinds[c] != kind:
            continue
        ids = features.GetCell(c).GetPointIds()
        paths[int(feature_id[c])] = [int(vertex[ids.GetId(i)]) for i in range(ids.GetNumberOfIds())]
    return [paths[f] for f in sorted(paths)]


def snap(mesh, vertex, strategy="adjacent", radius=None, hops=3, rule="coarse-to-fine"):
    """Snaps file vertex `vertex` to the nearest feature (paper 3.4.1) as `meshwire-cli snap`
    does; returns (end, trajectory) in file ids. `mesh`: a path, a vtkPolyData or fields()."""
    surface = _as_mesh(mesh)
    if surface.GetPointData().GetArray("AC") is None:
        surface = fields(surface)
    point = _point_of_file_id(surface)
    ids = file_ids(surface)
    snapper = vtkMeshWireSnapper()
    snapper.SetStrategy(_index(SNAP_STRATEGIES, strategy, "strategy"))
    if radius is not None:
        snapper.SetRadius(radius)
    snapper.SetHops(hops)
    snapper.SetCoarseToFine(_index(("paper", "coarse-to-fine"), rule, "rule") == 1)
    trajectory = vtkIdList()
    end = snapper.Snap(surface, point(vertex), trajectory)
    if end < 0:
        raise RuntimeError("snap failed (see VTK's error above)")
    path = [int(ids[trajectory.GetId(i)]) for i in range(trajectory.GetNumberOfIds())]
    return int(ids[end]), path


def write_vtp(data, path):
    """Writes a vtkPolyData as .vtp (binary, zlib), as meshwire-cli's exports."""
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(data)
    if not writer.Write():
        raise OSError(f"cannot write {path}")
