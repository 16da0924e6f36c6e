# app/: the two executables. meshwire-cli is the headless contract (ARCHITECTURE.md);
# meshwire is the Qt6 desktop application.
file(GLOB cli_sources CONFIGURE_DEPENDS cli/*.cpp)
add_executable(meshwire-cli ${cli_sources} huge_page_malloc.cpp)
target_link_libraries(meshwire-cli PRIVATE meshwire_vtkfilters CLI11::CLI11 nlohmann_json::nlohmann_json)
# The Boost Graph Library is a benchmark-only anchor of `bench` (issue 6); its Dijkstra is
# header-only.
find_package(Boost REQUIRED)
target_link_libraries(meshwire-cli PRIVATE Boost::headers)
meshwire_warnings(meshwire-cli)
vtk_module_autoinit(TARGETS meshwire-cli MODULES ${VTK_LIBRARIES})

if(TARGET meshwire_ui)
  file(GLOB gui_sources CONFIGURE_DEPENDS gui/*.cpp)
  if(gui_sources)
    add_executable(meshwire ${gui_sources} huge_page_malloc.cpp)
    target_link_libraries(meshwire PRIVATE meshwire_ui CLI11::CLI11)
    # Resources are found beside the binary, never in the checkout: ../share/meshwire is
    # /usr/share/meshwire when installed and build/share/meshwire (copied here) when built.
    target_compile_definitions(meshwire PRIVATE MESHWIRE_RESOURCE_RELATIVE="../share/meshwire")
    foreach(resource molar.off molar.off.json)
      add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/share/meshwire/${resource}
        COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/resources/${resource}
          ${CMAKE_BINARY_DIR}/share/meshwire/${resource}
        DEPENDS ${PROJECT_SOURCE_DIR}/resources/${resource})
      list(APPEND meshwire_resources ${CMAKE_BINARY_DIR}/share/meshwire/${resource})
    endforeach()
    add_custom_target(meshwire_resources DEPENDS ${meshwire_resources})
    add_dependencies(meshwire meshwire_resources)
    meshwire_warnings(meshwire)
    vtk_module_autoinit(TARGETS meshwire MODULES ${VTK_LIBRARIES})
  endif()
endif()
