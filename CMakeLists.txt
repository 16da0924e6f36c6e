# MeshWire: user-steered feature lines on triangle meshes (Yoo & Ha 2005).
# Layers link only downward: app -> ui -> vtkfilters -> core (Eigen only).
cmake_minimum_required(VERSION 3.20)
project(MeshWire VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MESHWIRE_BUILD_GUI "Build the Qt6 desktop application" ON)
option(MESHWIRE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESHWIRE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MESHWIRE_PYTHON "Wrap the vtkMeshWire* filters for VTK's Python (python3-vtk9)" ON)
option(MESHWIRE_WITH_VTK "Build the VTK layers (vtkfilters, ui, app); OFF builds core and its tests only" ON)

if(MESHWIRE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)

include(cmake/MeshWireTargets.cmake)
configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/meshwire/version.h @ONLY)

enable_testing()
add_subdirectory(core)
if(MESHWIRE_WITH_VTK AND NOT MESHWIRE_FUZZ)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersGeneral FiltersModeling
    FiltersSources IOGeometry IOPLY IOLegacy IOXML IOImage InteractionStyle RenderingCore
    RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionWidgets)
  include(cmake/MeshWireVtkModule.cmake)
  # Where the install puts meshwire-cli-full, the VTK half of meshwire-cli (app/CMakeLists.txt).
  set(MESHWIRE_CLI_FULL_DIR lib/meshwire)
  if(MESHWIRE_BUILD_GUI)
    find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)
    add_subdirectory(ui)
  endif()
  add_subdirectory(app)
endif()
add_subdirectory(tests)
include(cmake/MeshWirePackage.cmake)
