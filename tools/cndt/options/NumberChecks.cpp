#include "NumberChecks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace cndt::cli {

CLI::Validator positiveNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) return "'" + text + "' is not a number";
        if (errno == ERANGE || !std::isfinite(v) || !(v > 0.0))
          return "'" + text + "': must be a number greater than 0";
        return "";
      },
      "POSITIVE");
}

CLI::Validator wholeNumberIn(long long low, long long high) {
  return CLI::Validator(
      [low, high](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        const std::string range = std::to_string(low) + " to " + std::to_string(high);
        if (text.empty() || end != text.c_str() + text.size())
          return "'" + text + "' is not a whole number (" + range + ")";
        if (errno == ERANGE || v < low || v > high) return "'" + text + "': must be from " + range;
        return "";
      },
      "");
}

}  // namespace cndt::cli
