// The classic kernel in WebAssembly SIMD128 (compiled with -msimd128): 2 doubles, 4 floats per lane.
#include "core/terrain/classic_kernel_lanes.h"
#include "core/terrain/simd_lanes_simd128.h"

namespace sky::classic_kernel {

const Kernel kSimd128 = kernelOf<Simd128Lanes>();

}  // namespace sky::classic_kernel
