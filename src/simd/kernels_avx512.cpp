// The SIMD kernels for the "avx512" instruction set (kernels.hpp; compile flags in src/CMakeLists.txt).
#include "kernels.hpp"

// The variant with half the lanes (Kernels::half), then the full one.
#define PANTOSIM_SIMD_NAMESPACE avx512_half
#define PANTOSIM_SIMD_NAME "avx512"
#define PANTOSIM_SIMD_LANES 4
#define PANTOSIM_SIMD_HALF nullptr
#include "kernels.inc"
#undef PANTOSIM_SIMD_NAMESPACE
#undef PANTOSIM_SIMD_LANES
#undef PANTOSIM_SIMD_HALF

#define PANTOSIM_SIMD_NAMESPACE avx512
#define PANTOSIM_SIMD_LANES 8
#define PANTOSIM_SIMD_HALF &avx512_half::kernels()
#include "kernels.inc"
