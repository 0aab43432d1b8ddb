# The Python module `pqh` (pybind11): the extension pqh._pqh plus the pure-Python package around it.
#
# The interpreter: Python3_EXECUTABLE when given; otherwise the first of `python3` on PATH and
# /usr/bin/python3 that can import numpy (the module's arrays are numpy arrays, and its tests need
# pytest and Hypothesis next to numpy). On a machine whose PATH python3 is a pyenv build without
# numpy, that is Debian's /usr/bin/python3. ci/test runs pytest with the same interpreter
# (PQH_PYTHON, written into the build tree as python/interpreter.txt).
if(NOT Python3_EXECUTABLE)
  find_program(PQH_PATH_PYTHON3 NAMES python3 NO_CACHE)
  set(PQH_PYTHON_CANDIDATES ${PQH_PATH_PYTHON3} /usr/bin/python3)
  list(REMOVE_DUPLICATES PQH_PYTHON_CANDIDATES)
  foreach(candidate IN LISTS PQH_PYTHON_CANDIDATES)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE has_numpy
                      OUTPUT_QUIET ERROR_QUIET)
      if(has_numpy EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python the pqh module is built for")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pqh: Python module not built (needs python3-dev, python3-numpy and pybind11-dev)")
  return()
endif()
message(STATUS "pqh: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}, numpy ${Python3_NumPy_VERSION})")

# The build tree holds an importable package: build/<preset>/python/pqh/{__init__,testing}.py and
# the extension, so tests run with PYTHONPATH=build/<preset>/python before anything is installed.
set(PQH_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/pqh)
pybind11_add_module(pqh_python MODULE src/module.cpp)
set_target_properties(pqh_python PROPERTIES OUTPUT_NAME _pqh LIBRARY_OUTPUT_DIRECTORY ${PQH_PYTHON_PACKAGE_DIR})
target_link_libraries(pqh_python PRIVATE pqh_core pqh_oracle pqh_bench pqh_warnings)
# The static libraries end up in a shared object, so they are compiled position independent;
# -fno-semantic-interposition keeps the inlining of the default -fPIE code, so the command line and
# the benchmarks run the same machine code as without the module.
foreach(library pqh_core pqh_oracle pqh_bench pqh_qhull_peer)
  set_target_properties(${library} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${library} PRIVATE -fno-semantic-interposition)
  endif()
endforeach()

set(PQH_PYTHON_SOURCES pqh/__init__.py pqh/testing.py)
foreach(source IN LISTS PQH_PYTHON_SOURCES)
  configure_file(${source} ${CMAKE_CURRENT_BINARY_DIR}/${source} COPYONLY)
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/interpreter.txt "${Python3_EXECUTABLE}\n")

if(PQH_INSTALL)
  # The package goes to <prefix>/lib/pqh/python/pqh; an install into the configured prefix then
  # registers that directory with a pqh.pth file (see install_pth.cmake) so that the interpreter it
  # was built for, and the python3 on PATH when that is another build of the same Python version,
  # import it. `cmake --install --prefix OTHER` (a staging copy) registers nothing.
  set(PQH_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/pqh/python CACHE STRING
      "Where the pqh package is installed, relative to the prefix")
  option(PQH_PYTHON_REGISTER "On install, write pqh.pth into the site-packages of the Python(s) that can load the module" ON)
  install(TARGETS pqh_python LIBRARY DESTINATION ${PQH_PYTHON_INSTALL_DIR}/pqh)
  install(FILES ${PQH_PYTHON_SOURCES} DESTINATION ${PQH_PYTHON_INSTALL_DIR}/pqh)
  if(IS_ABSOLUTE "${PQH_PYTHON_INSTALL_DIR}")
    set(PQH_PACKAGE_PARENT "${PQH_PYTHON_INSTALL_DIR}")
  else()
    set(PQH_PACKAGE_PARENT "\${CMAKE_INSTALL_PREFIX}/${PQH_PYTHON_INSTALL_DIR}")  # the prefix at install time
  endif()
  if(PQH_PYTHON_REGISTER)
    install(CODE "
      set(PQH_BUILD_PYTHON \"${Python3_EXECUTABLE}\")
      set(PQH_CONFIGURED_PREFIX \"${CMAKE_INSTALL_PREFIX}\")
      set(PQH_PACKAGE_PARENT \"${PQH_PACKAGE_PARENT}\")
      set(PQH_PTH_STAGING \"${CMAKE_CURRENT_BINARY_DIR}/pth\")
      include(\"${CMAKE_CURRENT_SOURCE_DIR}/install_pth.cmake\")")
  endif()
endif()
