"""MeshWire for VTK's Python: the vtkMeshWire* filters and helpers for scripts.

The filters connect to any vtk pipeline (a vtkPLYReader into vtkMeshWireCurvatureFilter,
vtkMeshWireBlurFilter, vtkMeshWireCostFilter and vtkMeshWireFeaturePathFilter, ending in a
vtkXMLPolyDataWriter). The helpers speak in the file's own vertex ids, as meshwire-cli does.
"""

# The VTK modules the extension's classes derive from, loaded first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .meshwire_vtkfilters import (  # noqa: F401
    vtkMeshWireBlurFilter,
    vtkMeshWireCostFilter,
    vtkMeshWireCurvatureFilter,
    vtkMeshWireFeaturePathFilter,
    vtkMeshWireFieldFilter,
    vtkMeshWireFieldState,
    vtkMeshWireMeshReader,
    vtkMeshWireSnapper,
)
from ._helpers import (  # noqa: F401
    CURVATURE_KINDS,
    BLUR_MODES,
    COST_MODES,
    METHODS,
    SMOOTH_MODES,
    field_arrays,
    fields,
    file_ids,
    read_mesh,
    snap,
    trace,
    vertex_paths,
    write_vtp,
)
