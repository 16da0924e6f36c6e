# vtkfilters/: thin adapters from vtkPolyData to core (readers, pipeline filters, VTP export),
# built as a VTK module so VTK's own wrapper can give the vtkMeshWire* classes to Python.
file(GLOB meshwire_vtkfilters_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB meshwire_vtkfilters_all_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# The wrapped headers: the global vtkMeshWire* classes. The rest is plain C++ in meshwire::vtk.
set(meshwire_vtkfilters_wrapped
  ${CMAKE_CURRENT_SOURCE_DIR}/field_filter.h
  ${CMAKE_CURRENT_SOURCE_DIR}/curvature_filter.h
  ${CMAKE_CURRENT_SOURCE_DIR}/blur_filter.h
  ${CMAKE_CURRENT_SOURCE_DIR}/cost_filter.h
  ${CMAKE_CURRENT_SOURCE_DIR}/feature_path_filter.h
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_reader.h
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_state.h
  ${CMAKE_CURRENT_SOURCE_DIR}/snapper.h)
set(meshwire_vtkfilters_private ${meshwire_vtkfilters_all_headers})
list(REMOVE_ITEM meshwire_vtkfilters_private ${meshwire_vtkfilters_wrapped})
# Static, as before, so the programs carry no library of ours; position-independent so the
# Python extension module can link it.
vtk_module_add_module(MeshWire::meshwire_vtkfilters FORCE_STATIC
  SOURCES ${meshwire_vtkfilters_sources}
  HEADERS ${meshwire_vtkfilters_wrapped}
  PRIVATE_HEADERS ${meshwire_vtkfilters_private})
set_target_properties(meshwire_vtkfilters PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(meshwire_vtkfilters PUBLIC ${PROJECT_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/generated)
target_include_directories(meshwire_vtkfilters SYSTEM PUBLIC ${VTK_INCLUDE_DIRS})
target_link_libraries(meshwire_vtkfilters PUBLIC meshwire_core ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS meshwire_vtkfilters MODULES ${VTK_LIBRARIES})
meshwire_warnings(meshwire_vtkfilters)
