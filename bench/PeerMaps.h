#pragma once
// The interface bench_peers drives the other projects' maps through. Each
// peer lives in a translation unit of its own (built only with
// CNDT_BENCH_PEERS=ON, at the language standard the peer needs), so this
// header holds nothing of theirs and the benchmark itself stays C++17.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace cndt::bench {

/// A scan as the peers take it: world-frame points already cut to the
/// benchmark's range, and the sensor origin.
struct FlatScan {
  std::vector<float> xyz;  ///< x0 y0 z0 x1 y1 z1 ...
  float origin[3] = {0.f, 0.f, 0.f};
};

class PeerMap {
 public:
  virtual ~PeerMap() = default;
  /// Converts the scan into the peer's own point type. Not timed: the other
  /// structures are given their input ready-made too.
  virtual void stage(const FlatScan& scan) = 0;
  /// Inserts the staged scan into the map (the timed part).
  virtual void insertStaged() = 0;
  /// Work the peer defers until the map is read (timed once, after the last
  /// scan, and counted into the per-scan time).
  virtual void finish() {}
};

/// Null when the peer was not built into this executable.
std::unique_ptr<PeerMap> makeDufomap(double resolution, unsigned threads);
std::unique_ptr<PeerMap> makeBonxai(double resolution);

}  // namespace cndt::bench
