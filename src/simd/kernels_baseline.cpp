// The SIMD kernels for the "baseline" instruction set (kernels.hpp; compile flags in src/CMakeLists.txt).
#include "kernels.hpp"

#define PANTOSIM_SIMD_NAMESPACE baseline
#define PANTOSIM_SIMD_NAME "baseline"
#define PANTOSIM_SIMD_LANES 4
#include "kernels.inc"
