// The SIMD kernels for the "avx2" instruction set (kernels.hpp; compile flags in src/CMakeLists.txt).
#include "kernels.hpp"

#define PANTOSIM_SIMD_NAMESPACE avx2
#define PANTOSIM_SIMD_NAME "avx2"
#define PANTOSIM_SIMD_LANES 8
#include "kernels.inc"
