#include "cndt_octomap/detail/NdtCellPool.h"

#include <mutex>
#include <new>
#include <vector>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CNDT_POOL_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CNDT_POOL_ASAN 1
#endif
#ifdef CNDT_POOL_ASAN
#include <sanitizer/asan_interface.h>
#endif

namespace cndt::detail {

std::atomic<NdtCellPool::Chunk*> NdtCellPool::chunks_[NdtCellPool::kMaxChunks];

namespace {

struct PoolState {
  std::mutex mutex;
  std::vector<uint32_t> free_handles;
  uint64_t next = 1;  // handle 0 means "no payload"
  uint64_t in_use = 0;
};

PoolState& state() {
  static PoolState* s = new PoolState();  // outlives every static tree
  return *s;
}

}  // namespace

uint32_t NdtCellPool::allocate() {
  PoolState& s = state();
  uint32_t handle;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (!s.free_handles.empty()) {
      handle = s.free_handles.back();
      s.free_handles.pop_back();
    } else {
      if (s.next >= (uint64_t{1} << 32)) throw std::bad_alloc();
      handle = static_cast<uint32_t>(s.next++);
      const uint32_t chunk = handle >> kChunkBits;
      if (!chunks_[chunk].load(std::memory_order_relaxed)) {
        Chunk* c = new Chunk();
#ifdef CNDT_POOL_ASAN
        ASAN_POISON_MEMORY_REGION(c, sizeof(Chunk));
#endif
        chunks_[chunk].store(c, std::memory_order_release);
      }
    }
    ++s.in_use;
#ifdef CNDT_POOL_ASAN
    // Under the lock: a payload (116 bytes) shares an 8-byte shadow granule
    // with its neighbour, and two threads changing one shadow byte at once
    // leave it wrong (AddressSanitizer then reports a valid access).
    ASAN_UNPOISON_MEMORY_REGION(&at(handle), sizeof(NdtCell));
#endif
  }
  NdtCell* cell = &at(handle);
  *cell = NdtCell{};
  return handle;
}

void NdtCellPool::release(uint32_t handle) {
  if (handle == 0) return;
  PoolState& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
#ifdef CNDT_POOL_ASAN
  // A released payload must not be touched again: AddressSanitizer reports it.
  // (Under the lock, as in allocate.)
  ASAN_POISON_MEMORY_REGION(&at(handle), sizeof(NdtCell));
#endif
  s.free_handles.push_back(handle);
  --s.in_use;
}

uint64_t NdtCellPool::cellsInUse() {
  PoolState& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  return s.in_use;
}

}  // namespace cndt::detail
