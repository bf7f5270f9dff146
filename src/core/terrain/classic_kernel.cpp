// Which classic kernels this build has, and the choice at run time: AVX2 only where the CPU
// (and the operating system) supports it, asked once.
#include "core/terrain/classic_kernel.h"

namespace sky {

bool simdPathAvailable(SimdPath path) {
  switch (path) {
    case SimdPath::Scalar: return true;
#if SKYSCAPE_SIMD_X86
    case SimdPath::Sse2: return true;
    case SimdPath::Avx2: {
      static const bool cpuHasAvx2 = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
      }();
      return cpuHasAvx2;
    }
#endif
#if SKYSCAPE_SIMD_WASM
    case SimdPath::Simd128: return true;
#endif
    default: return false;
  }
}

SimdPath bestSimdPath() {
  const SimdPath fastestFirst[] = {SimdPath::Avx2, SimdPath::Sse2, SimdPath::Simd128};
  for (const SimdPath p : fastestFirst) {
    if (simdPathAvailable(p)) return p;
  }
  return SimdPath::Scalar;
}

namespace classic_kernel {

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

}  // namespace classic_kernel
}  // namespace sky
