#pragma once
// Per-point masks beside a SemanticKITTI sequence: MASKS/NNNNNN.bin holds one
// uint8 per point of velodyne/NNNNNN.bin, in the same order, 1 where the
// point is to be scored (e.g. `fov_mask/`, 1 where the point projects into
// the camera image: the only part of a scan that the annotations cover),
// 0 elsewhere.

#include <cstdint>
#include <string>
#include <vector>

namespace cndt::io {

/// Reads one mask file. Throws InputError if it is missing, holds a value
/// other than 0 or 1, or (expected_count >= 0) its size differs from the
/// scan's point count.
std::vector<uint8_t> readPointMask(const std::string& path, long long expected_count = -1);

/// The folder name looked for beside velodyne/ when no mask folder is named.
inline constexpr const char* kDefaultMaskFolder = "fov_mask";

/// SEQUENCE/fov_mask when `sequence` is a SemanticKITTI sequence folder
/// (with velodyne/) that has one, else "".
std::string findDefaultMaskFolder(const std::string& sequence);

}  // namespace cndt::io
