// The continents kernel in AVX2: 4 doubles per lane. This file is compiled with -mavx2 (not -mfma),
// and runs only where the CPU has AVX2 (classic_kernel.cpp asks it).
#include "core/terrain/continents_kernel_lanes.h"
#include "core/terrain/simd_lanes_avx2.h"

namespace sky::continents_kernel {

const Kernel kAvx2 = kernelOf<Avx2Lanes>();

}  // namespace sky::continents_kernel
