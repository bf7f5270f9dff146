// The heap in use, as the soak reads it: it grows by what is allocated and touched, and comes
// back when that is freed.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "core/report/heap.h"

namespace sky {
namespace {

TEST(Heap, GrowsByWhatIsAllocatedAndComesBackWhenFreed) {
  const long long before = heapInUseBytes();
  if (before < 0) GTEST_SKIP() << "this allocator tells nothing of its heap (WebAssembly's, a sanitizer's)";
  constexpr long long kBlock = 48ll << 20;
  auto block = std::make_unique<char[]>(kBlock);
  std::memset(block.get(), 1, kBlock);
  const long long held = heapInUseBytes();
  EXPECT_GE(held - before, kBlock) << "48 MB allocated, the heap grew by " << (held - before);
  EXPECT_LT(held - before, kBlock + (4ll << 20));
  block.reset();
  const long long after = heapInUseBytes();
  EXPECT_LT(after - before, 1ll << 20) << "freed, the heap kept " << (after - before) << " bytes";
}

TEST(Heap, IsSampledOnceAtEachSimulatedMinute) {
  if (heapInUseBytes() < 0) GTEST_SKIP() << "this allocator tells nothing of its heap (WebAssembly's, a sanitizer's)";
  HeapByMinute heap;
  heap.sample(0.0);
  heap.sample(59.9);
  EXPECT_TRUE(heap.megabytes().empty()) << "a figure before the first minute";
  heap.sample(60.0);
  heap.sample(61.0);
  ASSERT_EQ(heap.megabytes().size(), 1u) << "one figure for the first minute";
  EXPECT_GT(heap.megabytes()[0], 0.0);
  heap.sample(185.0);  // a frame that jumps past minutes two and three
  EXPECT_EQ(heap.megabytes().size(), 3u);
}

}  // namespace
}  // namespace sky
