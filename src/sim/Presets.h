#pragma once
// The scenario presets, one function each (scans = 0: the preset's default).

#include <cstdint>
#include <string>

#include "cndt_octomap/sim/Scenario.h"

namespace cndt::sim {

Scenario makeTinyScenario(uint64_t seed, size_t scans);
Scenario makeHighDynamicScenario(uint64_t seed, size_t scans);
Scenario makeLowDynamicScenario(uint64_t seed, size_t scans);
Scenario makeLifelongScenario(uint64_t seed, size_t scans);
Scenario makeParkingLotScenario(uint64_t seed, size_t scans);

/// A traversal driving straight along y = lane_y from x_start toward +x.
Traversal straightTraversal(const std::string& sequence, double x_start, double lane_y, double speed_mps,
                            size_t scans, double rate_hz);

/// Sequence folder names: "00", "01", ...
std::string sequenceName(size_t traversal);

}  // namespace cndt::sim
