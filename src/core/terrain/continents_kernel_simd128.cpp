// The continents kernel in WebAssembly SIMD128 (compiled with -msimd128): 2 doubles per lane.
#include "core/terrain/continents_kernel_lanes.h"
#include "core/terrain/simd_lanes_simd128.h"

namespace sky::continents_kernel {

const Kernel kSimd128 = kernelOf<Simd128Lanes>();

}  // namespace sky::continents_kernel
