# vtkfilters/ as a VTK module (vtk.module) and, with MESHWIRE_PYTHON, its Python wrapping as
# the `meshwire` package. Every destination is given: Debian's VTK records absolute install
# directories, which would otherwise leak into ours.
set(MESHWIRE_PYTHON_DESTINATION "lib/python3/dist-packages" CACHE STRING
  "Python package directory, relative to the install prefix (Debian's python3 reads /usr/lib/python3/dist-packages)")
vtk_module_scan(
  MODULE_FILES ${PROJECT_SOURCE_DIR}/vtkfilters/vtk.module
  REQUEST_MODULES MeshWire::meshwire_vtkfilters
  PROVIDES_MODULES meshwire_vtk_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES ${meshwire_vtk_modules}
  PACKAGE MeshWire
  INSTALL_HEADERS OFF
  INSTALL_EXPORT ""
  TARGETS_COMPONENT development
  ARCHIVE_DESTINATION lib/meshwire
  LIBRARY_DESTINATION lib/meshwire
  RUNTIME_DESTINATION bin
  HEADERS_DESTINATION include/meshwire
  CMAKE_DESTINATION lib/cmake/meshwire
  LICENSE_DESTINATION share/doc/meshwire
  HIERARCHY_DESTINATION lib/meshwire/hierarchy
  USE_EXTERNAL OFF
  ENABLE_WRAPPING ON)

# A sanitized extension cannot load into Debian's uninstrumented interpreter.
if(MESHWIRE_PYTHON AND NOT MESHWIRE_SANITIZE)
  # Debian's interpreter, whatever python3 comes first on PATH: python3-vtk9 is built for it.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  vtk_module_wrap_python(
    MODULES ${meshwire_vtk_modules}
    PYTHON_PACKAGE meshwire
    MODULE_DESTINATION ${MESHWIRE_PYTHON_DESTINATION}
    STATIC_MODULE_DESTINATION lib/meshwire
    CMAKE_DESTINATION lib/cmake/meshwire
    LIBRARY_DESTINATION lib/meshwire
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF
    COMPONENT meshwire
    TARGET MeshWire::meshwire_python)
  # The pure-Python part of the package beside the extension, in the build tree as installed.
  set(meshwire_python_dir ${CMAKE_BINARY_DIR}/${MESHWIRE_PYTHON_DESTINATION}/meshwire)
  file(GLOB meshwire_python_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/meshwire/*.py)
  set(meshwire_python_outputs)
  foreach(source ${meshwire_python_sources})
    get_filename_component(name ${source} NAME)
    add_custom_command(OUTPUT ${meshwire_python_dir}/${name}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${meshwire_python_dir}/${name}
      DEPENDS ${source})
    list(APPEND meshwire_python_outputs ${meshwire_python_dir}/${name})
  endforeach()
  add_custom_target(meshwire_python_package ALL DEPENDS ${meshwire_python_outputs})
  add_dependencies(meshwire_python_package meshwire_vtkfiltersPython)
  install(FILES ${meshwire_python_sources} DESTINATION ${MESHWIRE_PYTHON_DESTINATION}/meshwire
    COMPONENT meshwire)
  set(MESHWIRE_PYTHONPATH ${CMAKE_BINARY_DIR}/${MESHWIRE_PYTHON_DESTINATION})
endif()
