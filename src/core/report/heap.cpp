#include "core/report/heap.h"

#include <cstddef>
#include <cstdlib>  // glibc's version macros
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SKY_SANITIZED_ALLOCATOR 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SKY_SANITIZED_ALLOCATOR 1
#endif

namespace sky {

long long heapInUseBytes() {
#if defined(SKY_SANITIZED_ALLOCATOR)
  const long long used = 0;  // the sanitizer's allocator holds the heap, which glibc's figures leave out
#elif defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 m = mallinfo2();
  const long long used = static_cast<long long>(m.uordblks + m.hblkhd);
#else
  const long long used = 0;
#endif
  return used > 0 ? used : -1;
}

void HeapByMinute::sample(double simSeconds) {
  const auto minute = static_cast<std::size_t>(simSeconds / 60.0);
  if (minute <= megabytes_.size()) return;
  const long long bytes = heapInUseBytes();
  if (bytes < 0) return;  // the allocator tells nothing
  while (megabytes_.size() < minute) megabytes_.push_back(static_cast<double>(bytes) / (1024.0 * 1024.0));
}

}  // namespace sky
