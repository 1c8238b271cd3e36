#include "StagedFolder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "OutputPath.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"

namespace cndt::cli {
namespace {

namespace fs = std::filesystem;

// "sim/", "." and "a/../b" all name a folder whose sibling can be made.
std::string withoutTrailingSlash(const std::string& out) {
  std::string p = fs::absolute(out).lexically_normal().string();
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p;
}

void renameOrThrow(const fs::path& from, const fs::path& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw FileError(to.string(), std::string("cannot move the finished output into place (") + std::strerror(errno) +
                                     ")");
}

// Puts directory `from` at `to`, where a directory already is; the old one
// ends at `from` (removed with the staging folder).
void swapDirectories(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) return;
  // File systems without the exchange: two renames, briefly without `to`.
  const fs::path old = from.string() + ".old";
  renameOrThrow(to, old);
  renameOrThrow(from, to);
}

// Holds off SIGINT, SIGTERM and SIGHUP in this thread for its lifetime.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

 private:
  sigset_t previous_;
};

}  // namespace

StagedFolder::StagedFolder(const std::string& out) : out_(withoutTrailingSlash(out)) {
  std::error_code ec;
  if (fs::exists(out_, ec) && !fs::is_directory(out_, ec))
    throw FileError(out, "exists and is not a folder");
  const fs::path parent = fs::path(out_).parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) throw FileError(out, "cannot create the output folder (" + ec.message() + ")");
  removeStaleTemporaries(out_);
  staging_ = temporaryPathFor(out_);
  if (!fs::create_directory(staging_, ec) || ec)
    throw FileError(out, "cannot create a folder beside it (" + (ec ? ec.message() : "it exists") + ")");
  std::ofstream marker(fs::path(staging_) / kStagingMarker);
  marker << "cndt sim (process " << ::getpid() << ") is writing here; the folder is moved to " << out_
         << " when it is complete, or removed by the next cndt sim on it if the process was killed.\n";
  if (!marker) {
    fs::remove_all(staging_, ec);
    throw FileError(out, "cannot write in a folder beside it");
  }
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedFolder::commit(const std::vector<std::string>& files, const std::vector<std::string>& sequences,
                          const std::vector<std::string>& owned) {
  const SignalsHeld held;
  const fs::path staging(staging_), out(out_);
  std::error_code ec;
  if (!fs::exists(out, ec)) {
    renameOrThrow(staging, out);
    committed_ = true;
    fs::remove(out / kStagingMarker, ec);
    return;
  }
  for (const std::string& f : files) renameOrThrow(staging / f, out / f);
  for (const std::string& s : sequences) {
    const fs::path from = staging / s, to = out / s;
    fs::create_directories(to.parent_path(), ec);
    if (!fs::exists(to, ec)) {
      renameOrThrow(from, to);
      continue;
    }
    if (!fs::is_directory(to, ec)) throw FileError(to.string(), "exists and is not a folder");
    for (const std::string& name : owned) {
      const fs::path a = from / name, b = to / name;
      const bool staged = fs::exists(a, ec), there = fs::exists(b, ec);
      if (staged && there && fs::is_directory(b, ec))
        swapDirectories(a, b);
      else if (staged)
        renameOrThrow(a, b);  // a file replaces a file atomically
      else if (there)
        renameOrThrow(b, a);  // an output of an earlier run this one does not make: out with the staging folder
    }
  }
  fs::remove_all(staging, ec);
  committed_ = true;
}

std::string unfinishedSimulationNote(const std::string& input) {
  std::error_code ec;
  const fs::path dir = fs::absolute(input, ec).lexically_normal();
  for (fs::path p = dir; !p.empty() && p != p.root_path(); p = p.parent_path())
    if (fs::exists(p / kStagingMarker, ec))
      return "is part of the unfinished output of a cndt sim that was stopped or killed (" + p.string() +
             "; the next cndt sim on that output removes it): run cndt sim again";
  const fs::path summary = dir.parent_path().parent_path() / "scenario.txt";
  if (dir.parent_path().filename() == "sequences" && fs::is_regular_file(summary, ec))
    return "has no poses.txt, which cndt sim (" + summary.string() +
           ") writes last: the simulation did not finish; run cndt sim again (--pose identity would put "
           "every scan at the origin, a wrong map)";
  return "";
}

}  // namespace cndt::cli
