# ui/: the Qt6 widgets hosting VTK (no Qt5 QVTK widget on Debian for Qt6, see ARCHITECTURE.md).
# One library for every sub-folder (view/, window/, log/, ...); moc runs on their headers.
file(GLOB meshwire_ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h)
add_library(meshwire_ui STATIC ${meshwire_ui_sources})
set_target_properties(meshwire_ui PROPERTIES AUTOMOC ON)
target_include_directories(meshwire_ui PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
# Imported targets' include directories are SYSTEM, so VTK and Qt headers stay out of -Wall.
target_link_libraries(meshwire_ui PUBLIC meshwire_vtkfilters meshwire_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets nlohmann_json::nlohmann_json
  ${VTK_LIBRARIES})
meshwire_warnings(meshwire_ui)
vtk_module_autoinit(TARGETS meshwire_ui MODULES ${VTK_LIBRARIES})
