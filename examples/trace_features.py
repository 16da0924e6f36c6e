#!/usr/bin/python3
"""Trace two features on a mesh and save them for ParaView, with the curvature as numpy.

    /usr/bin/python3 examples/trace_features.py [MESH] [OUT.vtp]

Without MESH it uses the bundled synthetic molar (the checkout's or the installed one).
"""
import os
import sys

import meshwire

here = os.path.dirname(os.path.abspath(__file__))
bundled = next(p for p in (os.path.join(here, "..", "resources", "molar.off"),
                           "/usr/share/meshwire/molar.off") if os.path.exists(p))
mesh = sys.argv[1] if len(sys.argv) > 1 else bundled
out = sys.argv[2] if len(sys.argv) > 2 else "features.vtp"

surface = meshwire.fields(mesh)  # AC, BAC, FeatureMask and the wrapping weights, computed once
arrays = meshwire.field_arrays(surface)
print(f"{len(arrays['AC'])} vertices, {int(arrays['FeatureMask'].sum())} on features, "
      f"mean BAC {arrays['BAC'].mean():.3f}")

n = surface.GetNumberOfPoints()
start, _ = meshwire.snap(surface, n // 3)  # onto the nearest feature (file vertex ids)
print(f"vertex {n // 3} snaps to {start}")
features = meshwire.trace(surface, [[start, n // 2], [0, n - 1]], smooth="bspline")
for i, path in enumerate(meshwire.vertex_paths(features)):
    print(f"feature {i}: {len(path)} vertices, from {path[0]} to {path[-1]}")
meshwire.write_vtp(features, out)
print("wrote", out)
