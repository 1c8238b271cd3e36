#include "cndt_octomap/AtomicFile.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cndt_octomap/Errors.h"

namespace cndt {
namespace {

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// Flushes a file's (or folder's) data to the device; rename is only durable
// once both the file and its folder entry are on disk.
bool syncPath(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

// The temporary files being written right now, for removeLiveTemporaryFiles
// in a signal handler: a fixed table (no allocation, no lock), each slot
// free (0), being filled (1) or naming a live file (2). A slot is claimed
// before its file is created and freed after the file is renamed or removed,
// so the handler may unlink a name that no longer exists, never a finished
// file.
constexpr int kSlots = 64;
constexpr size_t kPathBytes = 4096;
struct LiveSlot {
  std::atomic<int> state{0};
  char path[kPathBytes];
};
LiveSlot g_live[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

class LiveTemporaryFile {
 public:
  explicit LiveTemporaryFile(const std::string& path) {
    if (path.size() >= kPathBytes) return;
    for (int i = 0; i < kSlots; ++i) {
      int expected = 0;
      if (g_live[i].state.compare_exchange_strong(expected, 1)) {
        std::memcpy(g_live[i].path, path.c_str(), path.size() + 1);
        g_live[i].state.store(2);
        slot_ = i;
        return;
      }
    }
  }
  ~LiveTemporaryFile() {
    if (slot_ >= 0) g_live[slot_].state.store(0);
  }
  LiveTemporaryFile(const LiveTemporaryFile&) = delete;
  LiveTemporaryFile& operator=(const LiveTemporaryFile&) = delete;

 private:
  int slot_ = -1;
};

// PID of NAME = PREFIX + "PID.N", or -1.
long writerPid(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  const std::string rest = name.substr(prefix.size());
  const size_t dot = rest.find('.');
  if (dot == 0 || dot == std::string::npos || dot + 1 == rest.size()) return -1;
  for (size_t i = 0; i < rest.size(); ++i)
    if (i != dot && (rest[i] < '0' || rest[i] > '9')) return -1;
  if (dot > 9) return -1;
  return std::stol(rest.substr(0, dot));
}

}  // namespace

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

void removeLiveTemporaryFiles() noexcept {
  for (LiveSlot& slot : g_live)
    if (slot.state.load() == 2) ::unlink(slot.path);
}

std::vector<std::string> staleTemporaryPaths(const std::string& path) {
  std::vector<std::string> stale;
  const std::string folder = folderOf(path);
  const auto slash = path.find_last_of('/');
  const std::string prefix = (slash == std::string::npos ? path : path.substr(slash + 1)) + ".tmp.";
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return stale;
  while (const dirent* entry = ::readdir(dir)) {
    const long pid = writerPid(entry->d_name, prefix);
    if (pid <= 0 || pid == ::getpid()) continue;
    // EPERM: the process exists (another user's); only ESRCH means gone.
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    stale.push_back(slash == std::string::npos ? std::string(entry->d_name)
                                                : (folder == "/" ? folder : folder + "/") + entry->d_name);
  }
  ::closedir(dir);
  std::sort(stale.begin(), stale.end());
  return stale;
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write) {
  const std::string tmp = temporaryPathFor(path);
  const LiveTemporaryFile live(tmp);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out.is_open())
      throw FileError(path, std::string("cannot create a file in its folder (") +
                                std::strerror(errno) + ")");
    try {
      write(out);
      out.flush();
    } catch (...) {
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    if (!out.good()) {
      out.close();
      std::remove(tmp.c_str());
      throw FileError(path, "writing failed (disk full or device error?)");
    }
  }
  if (!syncPath(tmp, false)) {
    std::remove(tmp.c_str());
    throw FileError(path, "could not flush the written data to disk");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw FileError(path, "could not move the finished file into place (" + why + ")");
  }
  syncPath(folderOf(path), true);  // best effort: some file systems refuse it
}

}  // namespace cndt
