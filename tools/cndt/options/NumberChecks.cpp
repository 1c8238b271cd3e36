#include "NumberChecks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace cndt::cli {

namespace {

// A real number option: `check` says what is wrong with a parsed finite
// value ("" when nothing is); text that is not a number, or a number out of
// double's range, is refused before it is asked.
template <typename Check>
CLI::Validator realNumber(const char* placeholder, const char* must_be, Check check) {
  return CLI::Validator(
      [must_be, check](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) return "'" + text + "' is not a number";
        if (errno == ERANGE || !std::isfinite(v) || !check(v)) return "'" + text + "': must be " + must_be;
        return "";
      },
      placeholder);
}

}  // namespace

CLI::Validator positiveNumber() {
  return realNumber("POSITIVE", "a number greater than 0", [](double v) { return v > 0.0; });
}

CLI::Validator finiteNumber() {
  return realNumber("", "a finite number", [](double) { return true; });
}

CLI::Validator openProbability() {
  return realNumber("", "a probability between 0 and 1 (exclusive)", [](double v) { return v > 0.0 && v < 1.0; });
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
