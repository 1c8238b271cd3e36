#pragma once
// Number parsing and printing for the text formats (poses, calib, x y z,
// log2graph). std::from_chars/to_chars: independent of the global locale, so
// a program running under a German locale still reads "1.5" and writes ".".

#include <string>
#include <string_view>
#include <vector>

namespace cndt::io::detail {

/// `text` without leading and trailing spaces, tabs and carriage returns.
std::string_view trim(std::string_view text);

/// The whitespace-separated tokens of `line` (space, tab, CR, and commas,
/// which some .xyz exporters use).
std::vector<std::string_view> splitFields(std::string_view line);

/// Tokens separated by space, tab and CR only: PCD's separators, where a
/// comma is part of a (malformed) value.
std::vector<std::string_view> splitWhitespace(std::string_view line);

/// Parses the whole of `token` as a double (a leading '+' allowed); false if
/// it is not a number or anything follows it. NaN and Inf parse: callers
/// that need finite values check them.
bool parseDouble(std::string_view token, double& value);

/// Scientific notation with `digits` digits after the point, like printf's
/// %.{digits}e.
std::string formatScientific(double value, int digits);

/// `token` as it may be quoted in an error message (shortened when long).
std::string quoteToken(std::string_view token);

}  // namespace cndt::io::detail
