#include "FrameRange.h"

#include <CLI/CLI.hpp>

#include <stdexcept>

namespace cndt::cli {
namespace {

struct Range {
  long long first = 0, last = 0, step = 1;
};

// "" if `text` is FIRST:LAST[:STEP] with FIRST <= LAST and STEP >= 1,
// otherwise why not.
std::string parseRange(const std::string& text, Range& range) {
  const std::vector<std::string> parts = CLI::detail::split(text, ':');
  if (parts.size() < 2 || parts.size() > 3) return "expected FIRST:LAST or FIRST:LAST:STEP, got '" + text + "'";
  long long values[3] = {0, 0, 1};
  for (size_t i = 0; i < parts.size(); ++i)
    if (!CLI::detail::lexical_cast(parts[i], values[i]))
      return "'" + parts[i] + "' in '" + text + "' is not an integer";
  range = {values[0], values[1], values[2]};
  if (range.first < 0 || range.last < 0) return "positions must be >= 0";
  if (range.first > range.last) return "FIRST must not be greater than LAST";
  if (range.step < 1) return "STEP must be >= 1";
  return "";
}

}  // namespace

void FrameRangeOption::addTo(CLI::App& app) {
  option_ = app.add_option("--frames", text_,
                           "Scans to insert from each INPUT: 0-based positions in the input's scan order, "
                           "FIRST to LAST inclusive, every STEP-th (default: all scans, step 1)")
                ->type_name("FIRST:LAST[:STEP]")
                ->check(
                    [](const std::string& text) {
                      Range range;
                      return parseRange(text, range);
                    },
                    "")
                ->default_str("");
}

bool FrameRangeOption::given() const { return option_ && option_->count() > 0; }

std::vector<size_t> FrameRangeOption::select(size_t scan_count) const {
  std::vector<size_t> picked;
  if (!given()) {
    for (size_t i = 0; i < scan_count; ++i) picked.push_back(i);
    return picked;
  }
  Range r;
  const std::string error = parseRange(text_, r);  // checked by CLI11 already
  if (!error.empty()) throw std::out_of_range("--frames " + text_ + ": " + error);
  if (static_cast<unsigned long long>(r.last) >= scan_count)
    throw std::out_of_range("--frames " + text_ + " is out of range: the input has " + std::to_string(scan_count) +
                            (scan_count == 1 ? " scan (position 0)"
                                             : " scans (positions 0 to " + std::to_string(scan_count - 1) + ")"));
  for (long long i = r.first; i <= r.last; i += r.step) picked.push_back(static_cast<size_t>(i));
  return picked;
}

}  // namespace cndt::cli
