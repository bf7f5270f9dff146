// The classic kernel in SSE2 (every x86-64 CPU): 2 doubles, 4 floats per lane.
#include "core/terrain/classic_kernel_lanes.h"
#include "core/terrain/simd_lanes_sse2.h"

namespace sky::classic_kernel {

const Kernel kSse2 = kernelOf<Sse2Lanes>();

}  // namespace sky::classic_kernel
