#include "Console.h"

#include <unistd.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace cndt::cli {

void printError(const std::string& message) { std::cerr << "cndt: error: " << message << std::endl; }

void printWarning(const std::string& message) { std::cerr << "cndt: warning: " << message << std::endl; }

bool isTerminal(std::FILE* stream) { return ::isatty(::fileno(stream)) == 1; }

std::string formatBytes(double bytes) {
  static const char* const units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int unit = 0;
  while (bytes >= 1024.0 && unit < 4) {
    bytes /= 1024.0;
    ++unit;
  }
  char text[32];
  if (unit == 0)
    std::snprintf(text, sizeof(text), "%.0f B", bytes);
  else
    std::snprintf(text, sizeof(text), bytes < 10.0 ? "%.2f %s" : "%.1f %s", bytes, units[unit]);
  return text;
}

std::string formatDuration(double seconds) {
  char text[32];
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  if (seconds < 60.0) {
    std::snprintf(text, sizeof(text), seconds < 10.0 ? "%.2f s" : "%.1f s", seconds);
    return text;
  }
  const long long total = std::llround(seconds);
  const long long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  if (h > 0)
    std::snprintf(text, sizeof(text), "%lld:%02lld:%02lld", h, m, s);
  else
    std::snprintf(text, sizeof(text), "%lld:%02lld", m, s);
  return text;
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;  // default stream format: %g with 6 significant digits
  return out.str();
}

}  // namespace cndt::cli
