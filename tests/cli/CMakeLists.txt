# CLI contract tests (issue 7): run the built meshwire-cli as a child process and check exit
# codes, stdout (one JSON object or nothing) and stderr for good, bad and difficult input.
meshwire_test(meshwire_tests_cli DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS meshwire_core meshwire_vtkfilters nlohmann_json::nlohmann_json)
target_compile_definitions(meshwire_tests_cli PRIVATE MESHWIRE_CLI_PATH="$<TARGET_FILE:meshwire-cli>")
add_dependencies(meshwire_tests_cli meshwire-cli)
