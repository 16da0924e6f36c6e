# vtkfilters/: thin adapters from vtkPolyData to core (readers, pipeline filters, VTP export).
file(GLOB meshwire_vtkfilters_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(meshwire_vtkfilters STATIC ${meshwire_vtkfilters_sources})
target_include_directories(meshwire_vtkfilters PUBLIC ${PROJECT_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/generated)
target_include_directories(meshwire_vtkfilters SYSTEM PUBLIC ${VTK_INCLUDE_DIRS})
target_link_libraries(meshwire_vtkfilters PUBLIC meshwire_core ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS meshwire_vtkfilters MODULES ${VTK_LIBRARIES})
meshwire_warnings(meshwire_vtkfilters)
