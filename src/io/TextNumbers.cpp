#include "TextNumbers.h"

#include <charconv>
#include <system_error>

namespace cndt::io::detail {

namespace {
bool isSeparator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }

template <typename IsSeparator>
std::vector<std::string_view> split(std::string_view line, IsSeparator is_separator) {
  std::vector<std::string_view> fields;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !is_separator(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

}  // namespace

std::string_view trim(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> splitFields(std::string_view line) { return split(line, isSeparator); }

std::vector<std::string_view> splitWhitespace(std::string_view line) {
  return split(line, [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

bool parseDouble(std::string_view token, double& value) {
  // from_chars rejects the '+' that printf-style writers may emit.
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

std::string formatScientific(double value, int digits) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::scientific, digits);
  return std::string(buffer, result.ptr);
}

std::string quoteToken(std::string_view token) {
  constexpr size_t kMax = 40;
  std::string out = "\"";
  for (char c : token.substr(0, kMax)) out += (c >= 32 && c < 127) ? c : '?';
  if (token.size() > kMax) out += "...";
  return out + "\"";
}

}  // namespace cndt::io::detail
