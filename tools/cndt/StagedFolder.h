#pragma once
// An output folder written out of sight and moved into place at the end, so
// that an interrupted or killed `cndt sim` leaves no half-written sequence
// (one without poses.txt, which is written last, would be read as a
// sequence without poses).
//
// The files go to a staging folder OUT.tmp.PID.N beside OUT (the naming of
// cndt::writeFileAtomically, so a killed run's folder is found the same
// way), marked by kStagingMarker. commit() then moves the results in: when
// OUT does not exist, with one rename; otherwise the named files and each
// sequence folder's own entries (velodyne/, poses.txt, ...) one rename each,
// directories swapped atomically with renameat2(RENAME_EXCHANGE), so any
// other file in OUT (a map written beside a sequence) stays. Signals are
// held off during the renames. Without commit() the staging folder is
// removed by the destructor.

#include <string>
#include <vector>

namespace cndt::cli {

class StagedFolder {
 public:
  /// Creates the staging folder beside `out` (and `out`'s parent folders if
  /// needed); throws cndt::FileError.
  explicit StagedFolder(const std::string& out);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where to write: the staging folder.
  const std::string& path() const { return staging_; }

  /// Moves the staged output into place. `files`: paths relative to the
  /// staging folder moved as they are (scenario.txt); `sequences`: folders
  /// relative to it (sequences/00) whose entries named in `owned` replace
  /// those of an existing folder of that name (an owned entry that was not
  /// staged is removed from it). Throws cndt::FileError.
  void commit(const std::vector<std::string>& files, const std::vector<std::string>& sequences,
              const std::vector<std::string>& owned);

 private:
  std::string out_;
  std::string staging_;
  bool committed_ = false;
};

/// For an input without poses.txt: why, when `cndt sim` left it unfinished
/// ("" otherwise). Inside a staging folder: the run was stopped or killed;
/// a sequence beside which (../../scenario.txt) cndt sim wrote its summary:
/// a run of an earlier cndt, which wrote in place and poses.txt last.
std::string unfinishedSimulationNote(const std::string& input);

}  // namespace cndt::cli
