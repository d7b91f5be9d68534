# The Python module `import qwell` (pybind11 over the library). Built into
# ${PROJECT_BINARY_DIR}/python/qwell/, so that PYTHONPATH=build/python works;
# installed into the interpreter's site path under the install prefix.

# The interpreter: the first python3 that has numpy (Debian's python3-numpy
# is for the system interpreter; a python3 earlier on PATH may lack it).
if(NOT Python3_EXECUTABLE)
  find_program(QWELL_PYTHON_ON_PATH NAMES python3)
  foreach(candidate ${QWELL_PYTHON_ON_PATH} /usr/bin/python3)
    if(EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
      if(numpy_missing EQUAL 0)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "Python interpreter of the qwell module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "qwell Python module: no Python 3 with its headers found (python3-dev); not built")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(NOT numpy_missing EQUAL 0)
  message(STATUS "qwell Python module: ${Python3_EXECUTABLE} has no numpy (python3-numpy); not built")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(STATUS "qwell Python module: pybind11 not found (pybind11-dev); not built")
  return()
endif()
message(STATUS "qwell Python module: for ${Python3_EXECUTABLE}")

set(QWELL_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/qwell)
pybind11_add_module(qwell_python MODULE NO_EXTRAS
  src/module.cpp
  src/certified_value.cpp
  src/faithful_evaluate.cpp
  src/check_binding.cpp
  src/escape_binding.cpp)
target_link_libraries(qwell_python PRIVATE qwell::qwell nlohmann_json::nlohmann_json)
target_compile_options(qwell_python PRIVATE ${QWELL_WARNINGS})
target_compile_definitions(qwell_python PRIVATE QWELL_VERSION="${PROJECT_VERSION}")
set_target_properties(qwell_python PROPERTIES OUTPUT_NAME _qwell LIBRARY_OUTPUT_DIRECTORY ${QWELL_PYTHON_PACKAGE_DIR})
# The pure-Python part of the package, copied beside the extension whenever it changes.
set(QWELL_PYTHON_SOURCES qwell/__init__.py)
set(QWELL_PYTHON_COPIES "")
foreach(file ${QWELL_PYTHON_SOURCES})
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/python/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${PROJECT_BINARY_DIR}/python/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND QWELL_PYTHON_COPIES ${PROJECT_BINARY_DIR}/python/${file})
endforeach()
add_custom_target(qwell_python_sources ALL DEPENDS ${QWELL_PYTHON_COPIES})
add_dependencies(qwell_python qwell_python_sources)

# Install: the interpreter's platlib, relative to the install prefix when it
# lies under it (Debian: lib/python3.11/dist-packages under /usr/local),
# otherwise the posix_prefix layout (lib/python3.X/site-packages).
if(NOT DEFINED QWELL_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import os, sys, sysconfig\nprefix = os.path.abspath(sys.argv[1])\nplat = sysconfig.get_path('platlib')\nrel = os.path.relpath(plat, prefix)\nprint(rel if not rel.startswith('..') else sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '.', 'base': '.'})[2:])"
    ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(QWELL_PYTHON_INSTALL_DIR ${platlib} CACHE STRING "Where cmake --install puts the qwell package (relative: under the prefix)")
endif()
install(TARGETS qwell_python LIBRARY DESTINATION ${QWELL_PYTHON_INSTALL_DIR}/qwell)
install(FILES ${QWELL_PYTHON_SOURCES} DESTINATION ${QWELL_PYTHON_INSTALL_DIR}/qwell)

# The pytest suite, by ctest; skipped (ctest's SKIP_RETURN_CODE) without pytest.
if(QWELL_BUILD_TESTS)
  add_test(NAME python_module
    COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=${PROJECT_BINARY_DIR}/python QWELL_CLI=$<TARGET_FILE:qwell_cli>
            ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_test(NAME python_example_numpy_model
    COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=${PROJECT_BINARY_DIR}/python
            ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py ${PROJECT_SOURCE_DIR}/examples/python)
  set_tests_properties(python_module python_example_numpy_model PROPERTIES SKIP_RETURN_CODE 77)
  # cmake --install puts an importable package into QWELL_PYTHON_INSTALL_DIR under the prefix.
  add_test(NAME python_module_installs
    COMMAND bash -c "prefix=$(mktemp -d) && trap 'rm -rf $prefix' EXIT && cmake --install ${PROJECT_BINARY_DIR} --prefix $prefix > /dev/null && cd $prefix && PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$prefix/${QWELL_PYTHON_INSTALL_DIR} ${Python3_EXECUTABLE} -c 'import qwell, sys; assert qwell.__file__.startswith(sys.argv[1]), qwell.__file__; print(qwell.constant(\"beta\", 40))' $prefix")
endif()
