// Which build of a hot loop to run: the AVX2 + FMA one where the CPU has both, else baseline
// x86-64. TETHYS_BASELINE_SIMD (any value) forces the baseline builds: a test hook, so that the
// suite checks them on machines that have AVX2 (tests/CMakeLists.txt). By feature, not by CPU name: GCC's target_clones("arch=haswell") dispatches on the CPU
// model (__builtin_cpu_is), so AMD EPYC machines ran the baseline clones (measured: SSE2 divpd in
// the assembly's pair loop on this machine's EPYC).
#pragma once

#include <cstdlib>

namespace tethys::bem {

[[nodiscard]] inline bool cpu_has_avx2_fma() {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                          std::getenv("TETHYS_BASELINE_SIMD") == nullptr;
  return has;
}

}  // namespace tethys::bem
