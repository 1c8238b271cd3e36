#pragma once
// Storage of cell payloads behind 32-bit handles, so that a
// ClusteredNdtOcTreeNode is the size of an octomap::OcTreeNode (16 bytes):
// the handle sits in the tail padding of OcTreeNode. Free cells and inner
// nodes -- most of a map -- thus cost exactly what they cost in OcTree.
//
// One pool serves the process (as malloc does): payloads live in chunks of
// 4096 cells that are never moved, so a handle resolves with two loads and
// no lock; allocation and release take a mutex. Limits: 2^32 - 1 payload
// cells in the process. Released cells are reused; chunks are kept.

#include <atomic>
#include <cstdint>

#include "cndt_octomap/NdtCell.h"

namespace cndt::detail {

class NdtCellPool {
 public:
  static constexpr uint32_t kChunkBits = 12;
  static constexpr uint32_t kChunkSize = 1u << kChunkBits;
  static constexpr uint32_t kMaxChunks = 1u << (32 - kChunkBits);

  /// A default-constructed cell; never returns 0 (the "no payload" handle).
  /// Throws std::bad_alloc when the pool is exhausted.
  static uint32_t allocate();
  /// Returns a cell to the pool (handle 0 is ignored).
  static void release(uint32_t handle);

  static NdtCell& at(uint32_t handle) {
    return chunks_[handle >> kChunkBits].load(std::memory_order_acquire)->cells[handle & (kChunkSize - 1)];
  }

  /// Cells handed out and not released (all trees of the process).
  static uint64_t cellsInUse();

 private:
  struct Chunk {
    NdtCell cells[kChunkSize];
  };
  static std::atomic<Chunk*> chunks_[kMaxChunks];
};

}  // namespace cndt::detail
