#pragma once
// Progress of a run over scans, on stderr (stdout keeps the summary):
//   - on a terminal, a bar redrawn in place:
//       cndt map [##########..........]  12/101 scans  3.4 scans/s  0:27 left
//   - otherwise (logs, pipes, CI), a plain line at every further 10 %:
//       cndt map: 12/101 scans (11%), 3.4 scans/s, 0:27 left
//   - nothing under --quiet.

#include <chrono>
#include <cstddef>
#include <string>

namespace cndt::cli {

class ScanProgress {
 public:
  enum class Style { Off, Bar, Lines };
  /// Off when quiet, Bar when stderr is a terminal, Lines otherwise.
  static Style styleFor(bool quiet);

  ScanProgress(size_t total_scans, Style style, std::string label);
  /// Call after each scan with the number of scans done so far.
  void update(size_t done);
  /// Ends the bar's line (a no-op for the other styles).
  void finish();

 private:
  double elapsedSeconds() const;
  std::string rateAndEta(size_t done, double elapsed) const;

  size_t total_;
  Style style_;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  double last_draw_s_ = -1.0;
  size_t last_decile_ = 0;
  bool drawn_ = false;
};

}  // namespace cndt::cli
