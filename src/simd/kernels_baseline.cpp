// The SIMD kernels for the "baseline" instruction set (kernels.hpp; compile flags in src/CMakeLists.txt).
#include "kernels.hpp"

// The variant with half the lanes (Kernels::half), then the full one.
#define PANTOSIM_SIMD_NAMESPACE baseline_half
#define PANTOSIM_SIMD_NAME "baseline"
#define PANTOSIM_SIMD_LANES 2
#define PANTOSIM_SIMD_HALF nullptr
#include "kernels.inc"
#undef PANTOSIM_SIMD_NAMESPACE
#undef PANTOSIM_SIMD_LANES
#undef PANTOSIM_SIMD_HALF

#define PANTOSIM_SIMD_NAMESPACE baseline
#define PANTOSIM_SIMD_LANES 4
#define PANTOSIM_SIMD_HALF &baseline_half::kernels()
#include "kernels.inc"
