// The heap the C library's allocator holds in use: what a leak grows, and what the soak
// (tests/bench/soak.mjs) compares at the same point of each of its rounds. Unlike the resident
// memory it leaves out what the allocator keeps free for later and the GPU driver's own.
#pragma once

#include <vector>

namespace sky {

// Bytes in use: glibc's mallinfo2 (the arenas' chunks in use and the blocks mapped on their own).
// -1 where the allocator tells nothing: another C library (Emscripten's mallinfo answers zeros, or
// leaves out large blocks), or a sanitizer's allocator, whose heap glibc's figures leave out.
long long heapInUseBytes();

// The heap in use at each simulated minute (the stats' heapMBByMinute), taken at the first frame
// at or past each: a scripted run samples the same points however fast the machine is. A frame
// that passes several minutes at once gives each of them its figure.
class HeapByMinute {
 public:
  void sample(double simSeconds);  // once a frame
  const std::vector<double>& megabytes() const { return megabytes_; }

 private:
  std::vector<double> megabytes_;
};

}  // namespace sky
