// Run-time choice of the SIMD kernel variant (kernels.hpp).
#include <cstdlib>
#include <cstring>

#include "kernels.hpp"

namespace pantosim::simd {
namespace {

// Variants this processor can run, narrowest first.
int supported(const Kernels** out) {
  int count = 0;
  out[count++] = &baseline::kernels();
#if defined(PANTOSIM_SIMD_X86)
  __builtin_cpu_init();
  const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                  __builtin_cpu_supports("bmi2");
  if (v3) out[count++] = &avx2::kernels();
  if (v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq")) {
    out[count++] = &avx512::kernels();
  }
#endif
  return count;
}

const Kernels& choose() {
  const Kernels* all[3];
  const int count = supported(all);
  const char* wanted = std::getenv("PANTOSIM_SIMD");
  if (wanted != nullptr && *wanted != '\0') {
    // The named variant if it runs here, else the widest that does.
    for (int i = 0; i < count; ++i) {
      if (std::strcmp(all[i]->name, wanted) == 0) return *all[i];
    }
  }
  return *all[count - 1];
}

}  // namespace

const Kernels& simd_kernels() {
  static const Kernels& chosen = choose();
  return chosen;
}

int available_kernels(const Kernels** out, int capacity) {
  const Kernels* all[3];
  const int count = supported(all);
  int n = 0;
  for (int i = 0; i < count && n < capacity; ++i) out[n++] = all[i];
  return n;
}

}  // namespace pantosim::simd
