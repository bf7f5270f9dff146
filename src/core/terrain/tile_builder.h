// Builds tile meshes off the main thread: a small pool of worker threads, or, where there are
// none (a page that is not cross-origin isolated), on the caller within a time budget per frame.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/terrain/terrain.h"

namespace sky {

class TileBuilder {
 public:
  // `workers` = 0: nothing runs in the background; call buildOnCaller() each frame.
  TileBuilder(std::shared_ptr<const Terrain> terrain, int workers);
  ~TileBuilder();
  TileBuilder(const TileBuilder&) = delete;
  TileBuilder& operator=(const TileBuilder&) = delete;

  void submit(const TileKey& key);
  // Builds queued tiles on this thread until `budgetSeconds` have passed and at least `minTiles`
  // are built. Returns the number built.
  int buildOnCaller(double budgetSeconds, int minTiles = 1);
  // Finished meshes, in completion order.
  std::vector<std::unique_ptr<TileMesh>> collect();

  std::size_t queued() const;
  int workers() const { return static_cast<int>(threads_.size()); }

 private:
  bool buildOne(TileScratch& scratch);
  void workerLoop();

  std::shared_ptr<const Terrain> terrain_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<TileKey> queue_;
  std::vector<std::unique_ptr<TileMesh>> done_;
  std::vector<std::thread> threads_;
  TileScratch callerScratch_;
  bool stopping_ = false;
};

}  // namespace sky
