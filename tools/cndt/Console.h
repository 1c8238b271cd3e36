#pragma once
// Everything `cndt` prints goes through here (the library never prints):
// errors and warnings on stderr in one format, and number formatting shared
// by the summaries.
//
//   cndt: error: <file>: <problem>
//   cndt: warning: <file>: <problem>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace cndt::cli {

/// A command line that cannot work (bad option combination); exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void printError(const std::string& message);
void printWarning(const std::string& message);

/// Whether `stream` is a terminal (progress bars only go to terminals).
bool isTerminal(std::FILE* stream);

/// "812 B", "3.4 KiB", "12.3 MiB", "1.20 GiB".
std::string formatBytes(double bytes);
/// "0.42 s", "12.3 s", "4:05" (m:ss), "1:02:03" (h:mm:ss).
std::string formatDuration(double seconds);
/// Shortest form with up to 6 significant digits ("0.6", "255", "1e-05").
std::string formatNumber(double value);

}  // namespace cndt::cli
