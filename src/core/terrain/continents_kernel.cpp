// Which continents kernels this build has (classic_kernel.cpp makes the choice of path).
#include "core/terrain/continents_kernel.h"

namespace sky::continents_kernel {

const Kernel& kernelFor(SimdPath path) {
  switch (path) {
#if SKYSCAPE_SIMD_X86
    case SimdPath::Sse2: return kSse2;
    case SimdPath::Avx2: return simdPathAvailable(path) ? kAvx2 : kSse2;
#endif
#if SKYSCAPE_SIMD_WASM
    case SimdPath::Simd128: return kSimd128;
#endif
    default: return kScalar;
  }
}

}  // namespace sky::continents_kernel
