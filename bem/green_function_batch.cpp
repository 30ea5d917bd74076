// The default structure-of-arrays batch of a wave-part kernel: evaluate_many, transposed.
#include "bem/green_function.hpp"

#include <algorithm>

namespace tethys::bem {

void WaveGreenFunction::evaluate_soa(std::size_t count, const double* R, const double* z, const double* zeta,
                                     double* const out[8]) const {
  constexpr std::size_t block = 64;
  WavePart w[block];
  for (std::size_t i0 = 0; i0 < count; i0 += block) {
    const std::size_t n = std::min(block, count - i0);
    evaluate_many(n, R + i0, z + i0, zeta + i0, w);
    for (std::size_t k = 0; k < n; ++k) store_wave_part(w[k], out, i0 + k);
  }
}

}  // namespace tethys::bem
