# The Python package `pantosim`: the pybind11 extension pantosim._pantosim plus the pure-Python
# modules (plotting, reports, executor sweeps). Built when pybind11 and NumPy are found for the
# interpreter given by -DPython3_EXECUTABLE (Debian: /usr/bin/python3), off otherwise.
#
# Build tree: ${CMAKE_BINARY_DIR}/python/pantosim/ holds the extension and a copy of the
# package, so `PYTHONPATH=${CMAKE_BINARY_DIR}/python python3 -c "import pantosim"` works.
# Install: <prefix>/${PANTOSIM_PYTHON_INSTALL_DIR}/pantosim (docs/python.md). The build tree
# mirrors that place with a link, ${CMAKE_BINARY_DIR}/${PANTOSIM_PYTHON_INSTALL_DIR}/pantosim ->
# python/pantosim, so that the command line finds the package by one path relative to its
# executable in both (cmake/PantosimLayout.cmake).

find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
set(pybind11_FOUND "not looked for")
if(Python3_FOUND AND Python3_NumPy_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT TARGET pybind11::module)
  message(STATUS "pantosim: Python module OFF: needs a Python 3 interpreter with its "
                 "development files and NumPy (found: interpreter ${Python3_EXECUTABLE}, "
                 "NumPy ${Python3_NumPy_FOUND}) and pybind11 (found: ${pybind11_FOUND}); "
                 "on Debian: apt-get install pybind11-dev python3-numpy and configure with "
                 "-DPython3_EXECUTABLE=/usr/bin/python3")
  set(PANTOSIM_PYTHON_EXECUTABLE "" CACHE INTERNAL "interpreter of the pantosim Python package (empty: not built)")
  return()
endif()
message(STATUS "pantosim: Python module ON for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, "
               "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")

set(PANTOSIM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/pantosim)

set(PANTOSIM_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL
    "interpreter of the pantosim Python package (empty: not built)")

# pybind11 builds the module with -flto in optimised builds unless CMAKE_INTERPROCEDURAL_OPTIMIZATION
# is set. Its link then compiles the whole binding code in one serial step (57 LTRANS jobs,
# 1.6 min of the release build's, more under the sanitizers), for no gain: the bindings are
# thin and the physics is in libpantosim, which is not built for LTO. So it is off here.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
pybind11_add_module(_pantosim MODULE
  src/module.cpp
  src/spec_binding.cpp
  src/bind_specs.cpp
  src/bind_specs_line.cpp
  src/bind_specs_lists.cpp
  src/bind_specs_catenary.cpp
  src/bind_specs_pantograph.cpp
  src/bind_catenary.cpp
  src/bind_simulation.cpp
  src/bind_study.cpp)
target_link_libraries(_pantosim PRIVATE pantosim pantosim_warnings)
target_compile_options(_pantosim PRIVATE ${PANTOSIM_COLD_CODE_OPTIONS})
set_target_properties(_pantosim PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PANTOSIM_PYTHON_PACKAGE_DIR})

# The pure-Python part (the package and its subpackages, such as pantosim.studies, and the
# viewer's page assets), copied next to the extension on every build (edits show up after
# `cmake --build`).
file(GLOB_RECURSE PANTOSIM_PYTHON_SOURCES CONFIGURE_DEPENDS
  RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/pantosim
  ${CMAKE_CURRENT_SOURCE_DIR}/pantosim/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/pantosim/*.pyi
  ${CMAKE_CURRENT_SOURCE_DIR}/pantosim/py.typed
  ${CMAKE_CURRENT_SOURCE_DIR}/pantosim/viewer_assets/*)
# The vendored uPlot (third_party/uplot: pinned npm release and its licence) goes into the
# package as pantosim/_vendor/uplot/, where pantosim.viewer inlines it into view.html.
set(PANTOSIM_VENDORED_FILES LICENSE README.md uPlot.iife.min.js uPlot.min.css)
set(PANTOSIM_PYTHON_SOURCE_FILES)
foreach(name ${PANTOSIM_PYTHON_SOURCES})
  list(APPEND PANTOSIM_PYTHON_SOURCE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/pantosim/${name})
endforeach()
foreach(name ${PANTOSIM_VENDORED_FILES})
  list(APPEND PANTOSIM_PYTHON_SOURCES _vendor/uplot/${name})
  list(APPEND PANTOSIM_PYTHON_SOURCE_FILES ${PROJECT_SOURCE_DIR}/third_party/uplot/${name})
endforeach()
set(PANTOSIM_PYTHON_COPIES)
foreach(name source IN ZIP_LISTS PANTOSIM_PYTHON_SOURCES PANTOSIM_PYTHON_SOURCE_FILES)
  get_filename_component(target_dir ${PANTOSIM_PYTHON_PACKAGE_DIR}/${name} DIRECTORY)
  add_custom_command(OUTPUT ${PANTOSIM_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${target_dir}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${PANTOSIM_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${source}
    COMMENT "Copying python/pantosim/${name}")
  list(APPEND PANTOSIM_PYTHON_COPIES ${PANTOSIM_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(pantosim_python ALL DEPENDS ${PANTOSIM_PYTHON_COPIES})
add_dependencies(_pantosim pantosim_python)

# Install under the prefix at the interpreter's own relative site directory: the tail
# lib/pythonX.Y/{site,dist}-packages of its default platlib (Debian: lib/python3.11/dist-packages,
# which the interpreter searches under /usr/local; FindPython's Python3_SITEARCH gives Debian's
# system directory lib/python3/dist-packages instead, which it searches only under /usr).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(platlib MATCHES "(lib[^/]*/python[0-9.]+/(site|dist)-packages)$")
  set(default_dir ${CMAKE_MATCH_1})
else()
  set(default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(PANTOSIM_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING
    "Directory, relative to CMAKE_INSTALL_PREFIX, that receives the pantosim Python package")
install(TARGETS _pantosim LIBRARY DESTINATION ${PANTOSIM_PYTHON_INSTALL_DIR}/pantosim)
foreach(name source IN ZIP_LISTS PANTOSIM_PYTHON_SOURCES PANTOSIM_PYTHON_SOURCE_FILES)
  get_filename_component(subdir ${name} DIRECTORY)
  install(FILES ${source} DESTINATION ${PANTOSIM_PYTHON_INSTALL_DIR}/pantosim/${subdir})
endforeach()

# For the command line (`pantosim plot DIR` runs `<interpreter> -m pantosim.plot DIR` with the
# package on PYTHONPATH): the package's directory relative to the executable's, and the
# build-tree link that makes the same relative path hold in the build tree.
include(${PROJECT_SOURCE_DIR}/cmake/PantosimLayout.cmake)
pantosim_layout_link(${PANTOSIM_PYTHON_INSTALL_DIR}/pantosim ${PANTOSIM_PYTHON_PACKAGE_DIR}
                     pantosim_python_relative_package)
if(TARGET pantosim_cli)
  cmake_path(GET pantosim_python_relative_package PARENT_PATH pantosim_python_relative_dir)
  target_compile_definitions(pantosim_cli PRIVATE
    PANTOSIM_PYTHON_RELATIVE_DIR="${pantosim_python_relative_dir}")
endif()

# Tests: pytest on the build-tree package, with the command line for the bit-for-bit checks.
if(PANTOSIM_BUILD_TESTS)
  set(sanitizer_env)
  if(PANTOSIM_SANITIZE)
    # An extension built with ASan loads into the (uninstrumented) interpreter only with the
    # sanitizer runtimes preloaded; the interpreter's own allocations are not ours to report.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                    OUTPUT_VARIABLE ubsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(sanitizer_env "LD_PRELOAD=${asan_runtime}:${ubsan_runtime}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(pytest_missing)
    message(STATUS "pantosim: python_tests not registered: pytest is missing for "
                   "${Python3_EXECUTABLE} (Debian: apt-get install python3-pytest)")
  else()
    add_test(NAME python_tests
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -m "not browser"
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    # The viewer in headless Chromium (python/tests/test_viewer_browser.py), on its own so that
    # it runs beside the other Python tests and alone: ctest -L browser. -s prints its timings.
    # Not under the sanitizers: the page does not exercise the library, and its 2 km run would
    # take most of the sanitizer pass.
    if(NOT PANTOSIM_SANITIZE)
      add_test(NAME python_browser_tests
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -s -p no:cacheprovider -m browser
                       ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    endif()
    set(test_env
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
      "PYTHONDONTWRITEBYTECODE=1"
      "MPLBACKEND=Agg"
      "PANTOSIM_CASES_DIR=${PROJECT_SOURCE_DIR}/cases")
    if(TARGET pantosim_cli)
      list(APPEND test_env "PANTOSIM_CLI=$<TARGET_FILE:pantosim_cli>")
    endif()
    list(APPEND test_env ${sanitizer_env})
    # Under the sanitizers the whole suite takes about 140 s alone on two cores (every run is
    # several times slower), and ctest -j2 runs it beside the C++ tests.
    if(PANTOSIM_SANITIZE)
      set(python_timeout 900)
    else()
      set(python_timeout 300)
    endif()
    # COST: the longest test of the suite under the sanitizers (about 180 s), started first
    # (tests/CMakeLists.txt, PANTOSIM_TEST_COSTS).
    set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${test_env}"
                         TIMEOUT ${python_timeout} LABELS python COST 180)
    if(NOT PANTOSIM_SANITIZE)
      set_tests_properties(python_browser_tests PROPERTIES ENVIRONMENT "${test_env}" TIMEOUT 300
                           LABELS "python;browser")
    endif()
  endif()
  # The package's __version__ (python/pantosim/__init__.py) must be the project's version
  # (CMakeLists.txt, pantosim/version.hpp); the two are kept equal by hand.
  add_test(NAME python_version
           COMMAND ${Python3_EXECUTABLE} -c
             "import sys, pantosim; v = pantosim.__version__; print('pantosim.__version__', v, 'project version', sys.argv[1]); sys.exit(v != sys.argv[1])"
             ${PROJECT_VERSION})
  set(version_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1"
                  ${sanitizer_env})
  set_tests_properties(python_version PROPERTIES ENVIRONMENT "${version_env}" LABELS python)
endif()
