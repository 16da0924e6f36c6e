# Helpers that give every MeshWire library and test the same warnings and layout:
# a library is every .cpp of one folder, a test executable every .cpp of one test folder.

function(meshwire_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# meshwire_library(NAME DIR dir DEPS targets...): one static library per folder.
function(meshwire_library name)
  cmake_parse_arguments(ARG "" "DIR" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${ARG_DIR}/*.cpp)
  if(NOT sources)
    # A folder still being written: keep the target so dependents link.
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
    return()
  endif()
  add_library(${name} STATIC ${sources})
  # Linked into the Python extension module too, which is a shared object.
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  meshwire_warnings(${name})
endfunction()

# meshwire_test(NAME DIR dir DEPS targets...): one GoogleTest executable per test folder.
function(meshwire_test name)
  cmake_parse_arguments(ARG "" "DIR" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${ARG_DIR}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} meshwire_test_support GTest::gtest_main GTest::gmock)
  meshwire_warnings(${name})
  # Tests name only the option fields they set (designated initializers) on purpose.
  target_compile_options(${name} PRIVATE -Wno-missing-field-initializers)
  include(GoogleTest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "MESHWIRE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;MESHWIRE_CGAL_DATA=${CMAKE_BINARY_DIR}/cgal-data")
endfunction()
