#pragma once
// Crash-safe file writing: content goes to a temporary file in the same
// folder, is flushed to disk and renamed over the target only once it is
// complete, so a reader sees either the old file or the new one, never half.
//
// The temporary file is named PATH.tmp.PID.N (PID: the writing process).
// A process that is killed while writing leaves it behind; the PID lets a
// later run tell such leftovers from the file of a writer still at work.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace cndt {

/// Calls `write` with a binary stream on a temporary file beside `path`,
/// then fsyncs it and renames it to `path`. If `write` throws or the stream
/// fails, the temporary file is removed, `path` is untouched and the
/// exception (or a FileError) propagates.
void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write);

/// A name for a temporary file or folder beside `path` in the scheme above,
/// unique within this process: PATH.tmp.PID.N.
std::string temporaryPathFor(const std::string& path);

/// Removes every temporary file that writeFileAtomically holds open in this
/// process at this moment (in any thread). Async-signal-safe (atomics and
/// unlink only): for a signal handler that ends the process at once, so that
/// it leaves no temporary file behind. Files beyond the first 64 written at
/// the same time, or with names over 4095 bytes, are not tracked.
void removeLiveTemporaryFiles() noexcept;

/// The temporary files and folders PATH.tmp.PID.N beside `path` whose PID
/// is not a running process: leftovers of a writer that was killed. Those of
/// a process still running (another writer of the same file) are not listed.
/// A PID reused since by an unrelated process hides its leftovers, which is
/// the safe side.
std::vector<std::string> staleTemporaryPaths(const std::string& path);

}  // namespace cndt
