#pragma once
// Checks on output paths made before any work starts, so that a long run
// does not end in an output it cannot write. The write itself is always
// crash-safe (temporary file + rename), so these checks only save time.

#include <string>
#include <vector>

namespace cndt::cli {

/// Lower-case extension with the dot (".ot"), "" if none.
std::string extensionOf(const std::string& path);

/// Throws cndt::FileError(path, ...) if `path` is a folder, or its folder
/// does not exist, is not a folder, or does not let this process create a
/// file in it (probed by creating and removing one).
void checkOutputWritable(const std::string& path);

/// For an output folder (`cndt sim -o`, `cndt convert -o`): the folder is
/// created when missing, but its parent must exist, as the folder of an
/// output file must. Throws cndt::FileError if `folder` is a file or its
/// parent does not exist or is not a folder.
void checkOutputFolder(const std::string& folder);

/// Removes the temporary files (PATH.tmp.PID.N) that a killed run writing
/// `path` left beside it, and the staging folders of a killed `cndt sim`
/// (those holding kStagingMarker), with one warning naming them. Leftovers of
/// a writer still running are not touched. checkOutputWritable calls it.
void removeStaleTemporaries(const std::string& path);

/// The file that marks a folder as `cndt sim`'s unfinished staging copy.
inline constexpr const char* kStagingMarker = ".cndt-sim-unfinished";

/// Whether a and b name the same existing file (after resolving links).
bool sameFile(const std::string& a, const std::string& b);

}  // namespace cndt::cli
