# cmake -DCLI=meshwire-cli -DOUT=meshwire-cli.1 -P man_page.cmake: the man page from --help
# (help2man), every command's own --help as a COMMANDS section, gzipped as Debian ships them.
set(commands info fields snap trace measure compare bench sample)
set(include "[COMMANDS]\n")
foreach(command ${commands})
  execute_process(COMMAND ${CLI} ${command} --help OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${CLI} ${command} --help failed")
  endif()
  # Literal text for troff: backslashes escaped, no line read as a request.
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(APPEND include ".SS ${command}\n.nf\n${text}\n.fi\n")
endforeach()
file(WRITE ${OUT}.h2m "${include}")
execute_process(
  COMMAND help2man --no-info --section 1
    --name "trace feature lines on triangle meshes from the command line"
    --include ${OUT}.h2m --output ${OUT} ${CLI}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed on ${CLI}")
endif()
execute_process(COMMAND gzip -9nf ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip failed on ${OUT}")
endif()
