# CLI contract tests: run the built meshwire-cli as a child process and check exit
# codes, stdout (one JSON object or nothing) and stderr for good, bad and difficult input.
meshwire_test(meshwire_tests_cli DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS meshwire_core meshwire_vtkfilters nlohmann_json::nlohmann_json)
target_compile_definitions(meshwire_tests_cli PRIVATE MESHWIRE_CLI_PATH="$<TARGET_FILE:meshwire-cli>"
  MESHWIRE_CLI_FULL_PATH="$<TARGET_FILE:meshwire-cli-full>")
add_dependencies(meshwire_tests_cli meshwire-cli meshwire-cli-full)
# The launcher's point is its link line: no VTK (nor Qt) in the whole ldd closure.
add_test(NAME meshwire_cli_launcher_links_no_vtk
  COMMAND ${CMAKE_COMMAND} -DLAUNCHER=$<TARGET_FILE:meshwire-cli>
    -DFULL=$<TARGET_FILE:meshwire-cli-full> -P ${CMAKE_CURRENT_SOURCE_DIR}/launcher_links_no_vtk.cmake)
