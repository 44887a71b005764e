// The SIMD kernels for the "avx512" instruction set (kernels.hpp; compile flags in src/CMakeLists.txt).
#include "kernels.hpp"

#define PANTOSIM_SIMD_NAMESPACE avx512
#define PANTOSIM_SIMD_NAME "avx512"
#define PANTOSIM_SIMD_LANES 8
#include "kernels.inc"
