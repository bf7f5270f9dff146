// The classic kernel one vertex at a time: the reference every SIMD path must equal bit for bit.
#include "core/terrain/classic_kernel_lanes.h"
#include "core/terrain/simd_lanes_scalar.h"

namespace sky::classic_kernel {

const Kernel kScalar = kernelOf<ScalarLanes>();

}  // namespace sky::classic_kernel
