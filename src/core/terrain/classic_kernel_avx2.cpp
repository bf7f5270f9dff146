// The classic kernel in AVX2: 4 doubles, 8 floats per lane. This file (and
// continents_kernel_avx2.cpp) is compiled with -mavx2 (not -mfma: no fused multiply-add), and runs
// only where the CPU has AVX2 (classic_kernel.cpp asks it); it includes nothing but the intrinsics
// (simd_lanes_avx2.h) and the kernel.
#include "core/terrain/classic_kernel_lanes.h"
#include "core/terrain/simd_lanes_avx2.h"

namespace sky::classic_kernel {

const Kernel kAvx2 = kernelOf<Avx2Lanes>();

}  // namespace sky::classic_kernel
