# app/: the programs. meshwire-cli is the headless contract (ARCHITECTURE.md): a VTK-free
# launcher that serves `info` on the native formats itself and execs meshwire-cli-full for the
# rest; meshwire is the Qt6 desktop application.

# What both CLI executables share, free of VTK: the root command, `info`, finding each other.
meshwire_library(meshwire_cli_common DIR cli_common
  DEPS meshwire_core_io CLI11::CLI11 nlohmann_json::nlohmann_json)
# Installed, the launcher is in bin/ and the full binary in MESHWIRE_CLI_FULL_DIR; each looks
# for the other beside itself first (the build tree), then at these relative paths.
file(RELATIVE_PATH full_from_launcher /prefix/bin /prefix/${MESHWIRE_CLI_FULL_DIR})
file(RELATIVE_PATH launcher_from_full /prefix/${MESHWIRE_CLI_FULL_DIR} /prefix/bin)
target_compile_definitions(meshwire_cli_common PRIVATE
  MESHWIRE_CLI_FULL_FROM_LAUNCHER="${full_from_launcher}"
  MESHWIRE_CLI_LAUNCHER_FROM_FULL="${launcher_from_full}")

file(GLOB cli_sources CONFIGURE_DEPENDS cli/*.cpp)
add_executable(meshwire-cli-full ${cli_sources} huge_page_malloc.cpp)
target_link_libraries(meshwire-cli-full PRIVATE meshwire_cli_common meshwire_vtkfilters
  CLI11::CLI11 nlohmann_json::nlohmann_json)
# The Boost Graph Library is a benchmark-only anchor of `bench`; its Dijkstra is
# header-only.
find_package(Boost REQUIRED)
target_link_libraries(meshwire-cli-full PRIVATE Boost::headers)
meshwire_warnings(meshwire-cli-full)
vtk_module_autoinit(TARGETS meshwire-cli-full MODULES ${VTK_LIBRARIES})

# No VTK on this link line: the start-up of `info` is the dynamic loader's work on it.
add_executable(meshwire-cli cli_launcher/main.cpp huge_page_malloc.cpp)
target_link_libraries(meshwire-cli PRIVATE meshwire_cli_common)
meshwire_warnings(meshwire-cli)
# Building the command users run builds all of it.
add_dependencies(meshwire-cli meshwire-cli-full)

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
