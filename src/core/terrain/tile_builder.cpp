#include "core/terrain/tile_builder.h"

#include <chrono>

#include "core/terrain/forest.h"

namespace sky {

TileBuilder::TileBuilder(std::shared_ptr<const Terrain> terrain, int workers)
    : terrain_(std::move(terrain)) {
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { workerLoop(); });
}

TileBuilder::~TileBuilder() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void TileBuilder::submit(const TileKey& key) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(key);
  }
  wake_.notify_one();
}

bool TileBuilder::buildOne(TileScratch& scratch) {
  TileKey key;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return false;
    key = queue_.front();
    queue_.pop_front();
  }
  auto mesh = std::make_unique<TileMesh>();
  if (key.level == kForestLevel) {
    terrain_->plantForest(key, *mesh, scratch);
  } else {
    terrain_->buildTile(key, *mesh, scratch);
    if (terrain_->params().trees) plantTrees(terrain_->seed(), terrain_->params(), *mesh);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  done_.push_back(std::move(mesh));
  return true;
}

int TileBuilder::buildOnCaller(double budgetSeconds, int minTiles) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  int built = 0;
  while (buildOne(callerScratch_)) {
    ++built;
    if (built >= minTiles && std::chrono::duration<double>(Clock::now() - start).count() >= budgetSeconds) break;
  }
  return built;
}

std::vector<std::unique_ptr<TileMesh>> TileBuilder::collect() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::unique_ptr<TileMesh>> out;
  out.swap(done_);
  return out;
}

std::size_t TileBuilder::queued() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

void TileBuilder::workerLoop() {
  TileScratch scratch;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
    }
    buildOne(scratch);
  }
}

}  // namespace sky
