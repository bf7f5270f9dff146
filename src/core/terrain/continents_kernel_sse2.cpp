// The continents kernel in SSE2 (every x86-64 CPU): 2 doubles per lane.
#include "core/terrain/continents_kernel_lanes.h"
#include "core/terrain/simd_lanes_sse2.h"

namespace sky::continents_kernel {

const Kernel kSse2 = kernelOf<Sse2Lanes>();

}  // namespace sky::continents_kernel
