#pragma once
// Checks of numeric options whose messages say what is wrong in the user's
// terms: "not a number", "must be > 0", "must be a whole number from 1 to
// 4096", instead of CLI11's generic "not in range 0 to <the largest double>".

#include <CLI/CLI.hpp>

namespace cndt::cli {

/// A finite number > 0.
CLI::Validator positiveNumber();
/// Any finite number (heights may be negative).
CLI::Validator finiteNumber();
/// A probability in (0, 1).
CLI::Validator openProbability();
/// A whole number in [low, high].
CLI::Validator wholeNumberIn(long long low, long long high);

}  // namespace cndt::cli
