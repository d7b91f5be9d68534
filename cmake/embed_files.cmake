# Embeds data files in a C++ source at build time (cmake -P), so that a changed table or
# catalogue recompiles one file instead of re-running the configure step, and verify reads
# no files at run time. The output is the template with @VARIABLE@ replaced:
#   MODE=text     VARIABLE = the one file FILES names, as it is;
#   MODE=entries  VARIABLE = one line per file, `    {"name", R"qwelltable(content)qwelltable"},`.
# FILES: the files, separated by "|" (file names only are written, in the order given).
#   cmake -DTEMPLATE=in -DOUTPUT=out -DVARIABLE=NAME -DMODE=text|entries -DFILES=a|b -P embed_files.cmake
foreach(required TEMPLATE OUTPUT VARIABLE MODE)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "embed_files.cmake: -D${required}= is required")
  endif()
endforeach()
string(REPLACE "|" ";" files "${FILES}")
set(${VARIABLE} "")
if(MODE STREQUAL "text")
  list(LENGTH files count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "embed_files.cmake: MODE=text takes one file, got ${count}")
  endif()
  file(READ "${files}" ${VARIABLE})
elseif(MODE STREQUAL "entries")
  foreach(file IN LISTS files)
    get_filename_component(name "${file}" NAME)
    file(READ "${file}" content)
    string(APPEND ${VARIABLE} "    {\"${name}\", R\"qwelltable(${content})qwelltable\"},\n")
  endforeach()
else()
  message(FATAL_ERROR "embed_files.cmake: MODE must be text or entries, got ${MODE}")
endif()
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
# configure_file keeps an unchanged output's time stamp; touch it so the build sees it as
# newer than the data it was made from (else the rule would run on every build).
file(TOUCH "${OUTPUT}")
