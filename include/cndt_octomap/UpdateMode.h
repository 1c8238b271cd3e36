#pragma once
// The three update models one ClusteredNdtOcTree can run.

#include <cstdint>
#include <string>

namespace cndt {

enum class UpdateMode : uint8_t {
  OctoMap = 0,        ///< OctoMap's own model: a ray per point, hit 0.7 / miss 0.4
  NdtOm = 1,          ///< NDT-OM (Saarinen et al. 2013): a ray per scan-local Gaussian
  ClusteredNdtOm = 2  ///< C-NDT-OM: NDT-OM evidence shared within object clusters
};

/// "octomap", "ndt-om" or "c-ndt-om".
const char* toString(UpdateMode mode);
/// Inverse of toString; throws std::invalid_argument naming the valid modes.
UpdateMode updateModeFromString(const std::string& name);

}  // namespace cndt
