#pragma once
// Opening input files with errors that name the file and say why, and exact
// reads that report truncation instead of returning short data.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace cndt::io::detail {

/// Size in bytes of the regular file at `path`; InputError if it does not
/// exist, is not a regular file, or cannot be opened for reading.
std::uintmax_t regularFileSize(const std::string& path);

/// `path` opened for binary reading; InputError (with the system's reason)
/// if that fails.
std::ifstream openForReading(const std::string& path);

/// Reads exactly `n` bytes or throws InputError(path, "truncated: ... `what`").
void readExactly(std::istream& in, void* destination, size_t n, const std::string& path,
                 const std::string& what);

/// The system's reason for the last failed open, e.g. "No such file or directory".
std::string lastSystemError();

}  // namespace cndt::io::detail
