// The continents kernel one point at a time: the reference every SIMD path must equal bit for bit.
#include "core/terrain/continents_kernel_lanes.h"
#include "core/terrain/simd_lanes_scalar.h"

namespace sky::continents_kernel {

const Kernel kScalar = kernelOf<ScalarLanes>();

}  // namespace sky::continents_kernel
