# libFuzzer targets: built only with -DMESHWIRE_FUZZ=ON and clang (scripts/fuzz).
# The core libraries get coverage instrumentation; the fuzzers link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MESHWIRE_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
endif()
foreach(lib meshwire_core_mesh meshwire_core_io meshwire_core_fields meshwire_core_sample meshwire_core_wrap
    meshwire_core_smooth meshwire_core_region meshwire_core_feature)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

function(meshwire_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE meshwire_core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  meshwire_warnings(${name})
endfunction()

meshwire_fuzzer(fuzz_off_reader off_reader_fuzzer.cpp)
meshwire_fuzzer(fuzz_mesh_algorithms mesh_algorithms_fuzzer.cpp fuzz_mesh_decoder.cpp)
# The readers and the pre-flight checks of VTK's formats live in core/io, which links no VTK.
meshwire_fuzzer(fuzz_file_checks file_checks_fuzzer.cpp)
meshwire_fuzzer(fuzz_ply_reader ply_reader_fuzzer.cpp)
meshwire_fuzzer(fuzz_stl_reader stl_reader_fuzzer.cpp)
