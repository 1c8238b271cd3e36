#pragma once
// The payload of a map cell that holds evidence beyond its log-odds: the
// Gaussian, the label histogram, its cluster and its recent evidence. Free
// cells and inner nodes carry none of it (a null pointer in the node).

#include <array>
#include <cstdint>

#include "cndt_octomap/LabelHistogram.h"
#include "cndt_octomap/NdtMoments.h"

namespace cndt {

struct NdtCell {
  NdtMoments moments;
  /// Regularised inverse covariance, derived from `moments` whenever they
  /// change (not stored in files); meaningful only when `gaussian_valid`.
  std::array<float, 6> inverse_covariance{};
  bool gaussian_valid = false;
  LabelHistogram labels;
  /// Cluster id, 0 when the cell is in no cluster.
  uint32_t cluster = 0;
  /// Membership delta in [0, 1] (0 outside clusters).
  float membership = 0.0f;
  /// Recent evidence: o, scans that hit the cell, and e, scans whose rays
  /// passed through its Gaussian without a hit, both decayed by gamma.
  float hits = 0.0f;
  float passes = 0.0f;

  bool operator==(const NdtCell& o) const {
    return moments == o.moments && gaussian_valid == o.gaussian_valid && labels == o.labels &&
           cluster == o.cluster && membership == o.membership && hits == o.hits &&
           passes == o.passes;
  }
};

}  // namespace cndt
