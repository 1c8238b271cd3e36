#pragma once
// Listing the frames of a folder-based log in a stable order.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cndt::io::detail {

/// Regular files in `folder` whose names end in `suffix` (compared without
/// case), sorted by name. InputError if the folder cannot be listed.
std::vector<std::filesystem::path> listFilesWithSuffix(const std::filesystem::path& folder,
                                                       const std::string& suffix);

/// The frame number a file stem spells ("000964" -> 964), or nothing when the
/// stem is not all decimal digits or too long to be one.
std::optional<size_t> frameNumberFromStem(const std::string& stem);

/// `text` in lower case (ASCII), for suffix comparisons.
std::string toLowerAscii(std::string text);

}  // namespace cndt::io::detail
