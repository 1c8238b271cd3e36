#pragma once
// Typed exceptions thrown by the library. The library never prints and never
// exits: every failure reaches the caller as one of these.

#include <stdexcept>
#include <string>

namespace cndt {

/// Base of every exception the library throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file could not be opened, written, flushed or renamed into place.
class FileError : public Error {
 public:
  FileError(const std::string& path, const std::string& problem)
      : Error(path + ": " + problem), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Input data (scan, label, pose, calibration, point-cloud or scan-graph
/// file) is malformed. The message names the file and the problem.
class InputError : public Error {
 public:
  InputError(const std::string& path, const std::string& problem)
      : Error(path + ": " + problem), path_(path), problem_(problem) {}
  const std::string& path() const { return path_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string path_;
  std::string problem_;
};

/// An .ot stream is truncated, corrupt, of another tree type, or of a format
/// version this build cannot read.
class MapFormatError : public Error {
 public:
  using Error::Error;
};

}  // namespace cndt
