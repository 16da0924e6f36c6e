# Qt Test GUI tests: one executable running every test class, under the display CI provides
# (`xvfb-run -a ctest`; the test never starts a server itself).
file(GLOB meshwire_ui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_library(meshwire_ui_test_support STATIC gui_test_support.cpp gui_test_support.h)
target_include_directories(meshwire_ui_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshwire_ui_test_support PUBLIC meshwire_ui meshwire_core_sample)
meshwire_warnings(meshwire_ui_test_support)

add_executable(meshwire_tests_ui test_main.cpp gui_test_registry.h ${meshwire_ui_test_sources})
set_target_properties(meshwire_tests_ui PROPERTIES AUTOMOC ON)
target_link_libraries(meshwire_tests_ui PRIVATE meshwire_ui_test_support meshwire_ui Qt6::Test)
meshwire_warnings(meshwire_tests_ui)
vtk_module_autoinit(TARGETS meshwire_tests_ui MODULES ${VTK_LIBRARIES})
# The crash-recovery test starts the real `meshwire` executable.
if(TARGET meshwire)
  add_dependencies(meshwire_tests_ui meshwire)
  target_compile_definitions(meshwire_tests_ui PRIVATE MESHWIRE_GUI_EXE="$<TARGET_FILE:meshwire>")
endif()
# The scripted seed-points test compares `meshwire` with `meshwire-cli`.
if(TARGET meshwire-cli)
  add_dependencies(meshwire_tests_ui meshwire-cli)
  target_compile_definitions(meshwire_tests_ui PRIVATE MESHWIRE_CLI_EXE="$<TARGET_FILE:meshwire-cli>")
endif()
add_test(NAME meshwire_tests_ui COMMAND meshwire_tests_ui)
set_tests_properties(meshwire_tests_ui PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# A manual look at the window: meshwire_ui_manual_view [MESH] [--array NAME] [--screenshot OUT.png]
add_executable(meshwire_ui_manual_view manual_view.cpp)
target_link_libraries(meshwire_ui_manual_view PRIVATE meshwire_ui_test_support meshwire_ui Qt6::Test)
meshwire_warnings(meshwire_ui_manual_view)
vtk_module_autoinit(TARGETS meshwire_ui_manual_view MODULES ${VTK_LIBRARIES})
