# Builds one layer probe (tests/CMakeLists.txt, qwell_layer_probe) and checks the outcome:
#   EXPECT=fail     the build fails, and fails because HEADER is not found from that layer
#   EXPECT=compile  the build succeeds
#   cmake -DBUILD_DIR=build -DTARGET=layer_probe_x -DEXPECT=fail|compile -DHEADER=qwell/a/b.hpp -P layer_probe.cmake
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(EXPECT STREQUAL "fail")
  # GCC: "<header>: No such file or directory"; Clang: "'<header>' file not found".
  string(FIND "${output}" "${HEADER}: No such file or directory" missing)
  if(missing EQUAL -1)
    string(FIND "${output}" "'${HEADER}' file not found" missing)
  endif()
  if(status EQUAL 0)
    message(FATAL_ERROR "${TARGET} compiled: ${HEADER} is reachable from a lower layer\n${output}")
  elseif(missing EQUAL -1)
    message(FATAL_ERROR "${TARGET} failed, but not for want of ${HEADER}:\n${output}")
  endif()
  message(STATUS "${TARGET}: ${HEADER} not found from this layer, as required")
elseif(EXPECT STREQUAL "compile")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${TARGET} did not compile:\n${output}")
  endif()
  message(STATUS "${TARGET}: compiles")
else()
  message(FATAL_ERROR "EXPECT must be fail or compile, got '${EXPECT}'")
endif()
