# Runs at install time (cmake --install): registers the installed pqh package with the Pythons that
# can load it, by a pqh.pth file in their site-packages (a .pth line is a directory added to
# sys.path at start-up).
#
# Inputs: PQH_BUILD_PYTHON (the interpreter the module was built for), PQH_PACKAGE_PARENT (the
# directory holding the installed pqh/ package), PQH_PTH_STAGING (a scratch directory).
#
# - The build interpreter always gets it. A site-packages the user cannot write (not root) is
#   replaced by the user's own (~/.local/lib/pythonX.Y/site-packages), which every build of the
#   same Python version reads.
# - The python3 on PATH at install time gets it too when it is another interpreter whose extension
#   suffix (EXT_SUFFIX: the Python version and ABI) is the build interpreter's, so it can load the
#   same extension. If that python3 cannot import numpy, the .pth also adds a directory holding a
#   link to the build interpreter's numpy package, which is a build for the same ABI. A numpy the
#   user installs into that interpreter later comes first on sys.path (site-packages precede .pth
#   entries), so the link never shadows it.
# - With DESTDIR set (packaging), or into a prefix other than the configured CMAKE_INSTALL_PREFIX
#   (`cmake --install --prefix STAGE`, as the consumer test does), nothing outside the prefix is
#   written.
if(NOT IS_ABSOLUTE "${PQH_PACKAGE_PARENT}")
  message(FATAL_ERROR "pqh: the Python package directory must be absolute: ${PQH_PACKAGE_PARENT}")
endif()
if(DEFINED ENV{DESTDIR} AND NOT "$ENV{DESTDIR}" STREQUAL "")
  message(STATUS "pqh: DESTDIR set: add ${PQH_PACKAGE_PARENT} to PYTHONPATH (no pqh.pth written)")
  return()
endif()
if(DEFINED PQH_CONFIGURED_PREFIX)
  get_filename_component(pqh_configured "${PQH_CONFIGURED_PREFIX}" REALPATH)
  get_filename_component(pqh_installing "${CMAKE_INSTALL_PREFIX}" REALPATH)
  if(NOT pqh_configured STREQUAL pqh_installing)
    message(STATUS "pqh: installing into ${CMAKE_INSTALL_PREFIX}, not the configured prefix ${PQH_CONFIGURED_PREFIX}: "
                   "add ${PQH_PACKAGE_PARENT} to PYTHONPATH (no pqh.pth written)")
    return()
  endif()
endif()

set(pqh_query [=[
import importlib.util, os, site, sys, sysconfig
def writable(path):
    while not os.path.isdir(path):
        if os.path.dirname(path) == path:
            return False
        path = os.path.dirname(path)
    return os.access(path, os.W_OK)
numpy = importlib.util.find_spec("numpy")
purelib = sysconfig.get_path("purelib")
if not writable(purelib) and site.ENABLE_USER_SITE:
    purelib = site.getusersitepackages()  # not root: the user's site-packages
print(sysconfig.get_config_var("EXT_SUFFIX"))
print(purelib)
print(numpy.submodule_search_locations[0] if numpy else "none")
print(sys.executable)
]=])

function(pqh_python_facts python prefix)
  execute_process(COMMAND "${python}" -c "${pqh_query}" OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0)
    set(${prefix}_OK FALSE PARENT_SCOPE)
    return()
  endif()
  string(STRIP "${out}" out)
  string(REPLACE "\n" ";" lines "${out}")
  list(GET lines 0 suffix)
  list(GET lines 1 site)
  list(GET lines 2 numpy)
  list(GET lines 3 executable)
  set(${prefix}_OK TRUE PARENT_SCOPE)
  set(${prefix}_SUFFIX "${suffix}" PARENT_SCOPE)
  set(${prefix}_SITE "${site}" PARENT_SCOPE)
  set(${prefix}_NUMPY "${numpy}" PARENT_SCOPE)
  set(${prefix}_EXECUTABLE "${executable}" PARENT_SCOPE)
endfunction()

# A macro, not a function: file(INSTALL) appends to CMAKE_INSTALL_MANIFEST_FILES in this scope, so
# install_manifest.txt lists the .pth and removing what the manifest lists removes it too.
macro(pqh_write_pth site lines)
  string(MD5 pqh_key "${site}")
  set(pqh_staged "${PQH_PTH_STAGING}/${pqh_key}/pqh.pth")
  string(REPLACE ";" "\n" pqh_text "${lines}")
  file(WRITE "${pqh_staged}" "${pqh_text}\n")
  file(INSTALL DESTINATION "${site}" TYPE FILE FILES "${pqh_staged}")
endmacro()

pqh_python_facts("${PQH_BUILD_PYTHON}" BUILD)
if(NOT BUILD_OK)
  message(WARNING "pqh: ${PQH_BUILD_PYTHON} did not run; add ${PQH_PACKAGE_PARENT} to PYTHONPATH")
  return()
endif()

find_program(path_python3 NAMES python3 NO_CACHE)
set(path_lines "")
if(path_python3)
  pqh_python_facts("${path_python3}" PATH)
  if(PATH_OK AND NOT PATH_EXECUTABLE STREQUAL BUILD_EXECUTABLE)
    if(NOT PATH_SUFFIX STREQUAL BUILD_SUFFIX)
      message(STATUS "pqh: ${path_python3} (${PATH_EXECUTABLE}) cannot load a ${BUILD_SUFFIX} module; "
                     "use ${PQH_BUILD_PYTHON}, or configure with -DPython3_EXECUTABLE=${path_python3}")
    else()
      set(path_lines "${PQH_PACKAGE_PARENT}")
      get_filename_component(bridge "${PQH_PACKAGE_PARENT}/../python-numpy" ABSOLUTE)
      # A numpy found through the bridge of an earlier install counts as none of its own.
      if((PATH_NUMPY STREQUAL "none" OR PATH_NUMPY STREQUAL "${bridge}/numpy") AND NOT BUILD_NUMPY STREQUAL "none")
        file(MAKE_DIRECTORY "${bridge}")
        file(CREATE_LINK "${BUILD_NUMPY}" "${bridge}/numpy" SYMBOLIC)
        list(APPEND path_lines "${bridge}")
        message(STATUS "pqh: ${PATH_EXECUTABLE} has no numpy: it gets ${BUILD_NUMPY} (same ABI) through ${bridge}")
      endif()
    endif()
  endif()
endif()

if(path_lines STREQUAL "")
  pqh_write_pth("${BUILD_SITE}" "${PQH_PACKAGE_PARENT}")
elseif(PATH_SITE STREQUAL BUILD_SITE)  # a shared site-packages (the user's): one file for both
  pqh_write_pth("${BUILD_SITE}" "${path_lines}")
else()
  pqh_write_pth("${BUILD_SITE}" "${PQH_PACKAGE_PARENT}")
  pqh_write_pth("${PATH_SITE}" "${path_lines}")
endif()
