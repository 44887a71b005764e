cmake_minimum_required(VERSION 3.25)
project(pantosim VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Dynamic interaction of railway pantographs and overhead contact lines")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PANTOSIM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(PANTOSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PANTOSIM_BUILD_TESTS "Build the test suite" ON)
option(PANTOSIM_BUILD_BENCH "Build the benchmarks" ON)
option(PANTOSIM_BUILD_APPS "Build the pantosim command line" ON)
option(PANTOSIM_BUILD_PYTHON "Build the Python module (needs pybind11 and NumPy)" ON)
option(PANTOSIM_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# The FE natural modes' shift-and-invert Lanczos (catenary/fe_modes.cpp; Debian: libspectra-dev).
find_package(Spectra 1.0 REQUIRED)
# Result files for other tools (report/data_files.hpp): MATLAB v7.3 files by libmatio, which
# writes them through HDF5, and plain HDF5 files by the HDF5 C library
# (Debian: libmatio-dev, which brings libhdf5-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio>=1.5)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5>=1.10)
include(cmake/PantosimMatio.cmake)

add_library(pantosim_warnings INTERFACE)
target_compile_options(pantosim_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${PANTOSIM_WARNINGS_AS_ERRORS}>:-Werror>)
# GCC's flow analysis under the sanitizers reports uninitialised reads inside the standard
# library's own code (std::regex, std::function) that do not happen; keep them warnings there.
if(PANTOSIM_SANITIZE AND PANTOSIM_WARNINGS_AS_ERRORS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(pantosim_warnings INTERFACE -Wno-error=maybe-uninitialized)
endif()
# The asan preset (CMakePresets.json) builds with -g1, line tables only: the sanitizers' reports
# still name function, file and line; a large file compiles about a fifth faster than with -g
# (python/src/bind_study.cpp: 69 s against 87 s) into an object of half the size.
if(PANTOSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# Under the sanitizers, the code the tests spend little of their time in (the tests themselves,
# the command line, the Python bindings, case reading, reports and studies) is compiled at -O1
# rather than the preset's -O2: GCC instruments it in about two thirds of the time, and the
# checks are the same. The physics (catenary, pantograph, simulation, kernels, statistics)
# keeps -O2, since the suite's time is its runs. Used with target_compile_options() and the
# library's source properties (src/CMakeLists.txt).
set(PANTOSIM_COLD_CODE_OPTIONS "")
if(PANTOSIM_SANITIZE)
  set(PANTOSIM_COLD_CODE_OPTIONS -O1)
endif()

add_subdirectory(src)
if(PANTOSIM_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps/pantosim)
endif()
if(PANTOSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PANTOSIM_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(PANTOSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(PANTOSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- version header ------------------------------------------------------------------------
# pantosim/version.hpp from the project version, into the build tree's include directory
# (installed with the other headers); src/version.cpp defines pantosim::version().
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/pantosim/version.hpp @ONLY)
target_include_directories(pantosim PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)

# ---- install and export -------------------------------------------------------------------
# <prefix>/bin/pantosim, include/pantosim/, lib/libpantosim.a, lib/cmake/pantosim/ (for
# find_package(pantosim) and pantosim::pantosim), share/pantosim/cases/, and the Python package
# (python/CMakeLists.txt). scripts/check-install installs to a scratch prefix and uses it all.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/pantosim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/pantosim/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pantosim)
install(TARGETS pantosim pantosim_warnings EXPORT pantosimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT pantosimTargets NAMESPACE pantosim::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pantosim)
configure_package_config_file(cmake/pantosimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pantosimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pantosim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pantosimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pantosimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/pantosimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pantosim)
install(DIRECTORY cases DESTINATION ${CMAKE_INSTALL_DATADIR}/pantosim)
