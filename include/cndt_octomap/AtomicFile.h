#pragma once
// Crash-safe file writing: content goes to a temporary file in the same
// folder, is flushed to disk and renamed over the target only once it is
// complete, so a reader sees either the old file or the new one, never half.

#include <functional>
#include <iosfwd>
#include <string>

namespace cndt {

/// Calls `write` with a binary stream on a temporary file beside `path`,
/// then fsyncs it and renames it to `path`. If `write` throws or the stream
/// fails, the temporary file is removed, `path` is untouched and the
/// exception (or a FileError) propagates.
void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write);

}  // namespace cndt
