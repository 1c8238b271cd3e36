#pragma once
// --frames FIRST:LAST[:STEP]: which scans of each input to use, by 0-based
// position in the source's scan order, LAST included.

#include <cstddef>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace cndt::cli {

class FrameRangeOption {
 public:
  void addTo(CLI::App& app);
  bool given() const;
  /// The positions selected in a source of `scan_count` scans (all of them
  /// without --frames). Throws std::out_of_range, whose message says why,
  /// if the range does not fit.
  std::vector<size_t> select(size_t scan_count) const;

 private:
  // One token, split by CLI11's own helpers: a vector option with a ':'
  // delimiter would also swallow the INPUTs that follow it.
  std::string text_;
  CLI::Option* option_ = nullptr;
};

}  // namespace cndt::cli
