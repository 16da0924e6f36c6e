# core/: pure C++17/20 + Eigen. No VTK and no Qt may appear here; the link lines enforce it.
meshwire_library(meshwire_core_mesh DIR mesh DEPS Eigen3::Eigen Threads::Threads)
meshwire_library(meshwire_core_fields DIR fields DEPS meshwire_core_mesh)
# Mesh file readers and their checks, one file per format (VTK's own formats stay in vtkfilters).
meshwire_library(meshwire_core_io DIR io DEPS meshwire_core_mesh)
meshwire_library(meshwire_core_sample DIR sample DEPS meshwire_core_mesh)
meshwire_library(meshwire_core_wrap DIR wrap DEPS meshwire_core_fields)
meshwire_library(meshwire_core_smooth DIR smooth DEPS meshwire_core_mesh)
meshwire_library(meshwire_core_region DIR region DEPS meshwire_core_mesh)
meshwire_library(meshwire_core_refine DIR refine DEPS meshwire_core_fields)
# The second pass of the wrapping methods on noisy scans: a profile fit across the path.
meshwire_library(meshwire_core_retrace DIR retrace DEPS meshwire_core_wrap)
meshwire_library(meshwire_core_measure DIR measure DEPS meshwire_core_fields meshwire_core_sample)
meshwire_library(meshwire_core_feature DIR feature DEPS meshwire_core_wrap meshwire_core_smooth
  meshwire_core_region meshwire_core_refine meshwire_core_retrace)
add_library(meshwire_core INTERFACE)
target_link_libraries(meshwire_core INTERFACE meshwire_core_mesh meshwire_core_io meshwire_core_fields
  meshwire_core_sample meshwire_core_wrap meshwire_core_smooth meshwire_core_region
  meshwire_core_refine meshwire_core_retrace meshwire_core_feature meshwire_core_measure)
