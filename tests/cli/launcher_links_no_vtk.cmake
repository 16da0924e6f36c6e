# cmake -DLAUNCHER=meshwire-cli -DFULL=meshwire-cli-full -P launcher_links_no_vtk.cmake: fails if
# ldd (the whole closure of shared libraries) of the launcher names VTK or Qt, or if the full
# binary's does not name VTK (then the pattern below would prove nothing).
foreach(binary LAUNCHER FULL)
  execute_process(COMMAND ldd ${${binary}} OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd ${${binary}} failed (${rc})")
  endif()
  string(REGEX MATCHALL "lib(vtk|Qt)[^ \t\n]*" found "${libs}")
  list(LENGTH found count)
  message(STATUS "${${binary}}: ${count} VTK/Qt libraries")
  if(binary STREQUAL "LAUNCHER" AND count GREATER 0)
    message(FATAL_ERROR "the launcher loads ${found}")
  endif()
  if(binary STREQUAL "FULL" AND count EQUAL 0)
    message(FATAL_ERROR "no libvtk in ldd of ${${binary}}: the check no longer sees VTK")
  endif()
endforeach()
