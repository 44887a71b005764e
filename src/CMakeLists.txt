file(GLOB_RECURSE PANTOSIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pantosim ${PANTOSIM_SOURCES})
# Case reading, reports and studies: cold code under the sanitizers (CMakeLists.txt).
if(PANTOSIM_COLD_CODE_OPTIONS)
  set(PANTOSIM_COLD_SOURCES ${PANTOSIM_SOURCES})
  list(FILTER PANTOSIM_COLD_SOURCES INCLUDE REGEX "/(case|report|study)/[^/]+\\.cpp$")
  set_source_files_properties(${PANTOSIM_COLD_SOURCES}
    PROPERTIES COMPILE_OPTIONS "${PANTOSIM_COLD_CODE_OPTIONS}")
endif()

# The FE and modal steps' hot loops (simd/) are compiled once per x86-64 instruction-set level
# and chosen at run time (docs/fe-model.md, "Speed"); elsewhere only the baseline variant is
# built and the other two files compile to the baseline code.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_definitions(pantosim PRIVATE PANTOSIM_SIMD_X86)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/simd/kernels_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/simd/kernels_avx512.cpp
    PROPERTIES COMPILE_OPTIONS "-march=x86-64-v4")
endif()
# Under the sanitizers the kernels keep AddressSanitizer and UBSan's other checks but not three
# whose checks sit inside their lane loops (on each pointer step, each constant-bound array index
# and each index product): with them GCC leaves those loops scalar, and the FE tests spent about
# a third of their sanitizer time there. What the three would catch in these loops (an index
# past its array) AddressSanitizer catches at the access.
if(PANTOSIM_SANITIZE)
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/simd/kernels_baseline.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/simd/kernels_avx2.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/simd/kernels_avx512.cpp
               APPEND PROPERTY COMPILE_OPTIONS
               -fno-sanitize=pointer-overflow,bounds,signed-integer-overflow)
endif()
# Eigen's heap blocks on 64-byte (cache-line) boundaries, so that the SIMD kernels' vector loads
# of the FE state never straddle two lines. Public: every translation unit that allocates or
# frees an Eigen object with the library must agree on it (Eigen keeps fixed-size objects'
# alignment, EIGEN_MAX_STATIC_ALIGN_BYTES, as it chooses).
target_compile_definitions(pantosim PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
add_library(pantosim::pantosim ALIAS pantosim)
target_include_directories(pantosim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pantosim
  PUBLIC Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
          Spectra::Spectra
          PkgConfig::MATIO PkgConfig::HDF5 $<BUILD_INTERFACE:pantosim_warnings>)
set_target_properties(pantosim PROPERTIES POSITION_INDEPENDENT_CODE ON)
