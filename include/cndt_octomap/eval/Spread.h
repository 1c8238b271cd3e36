#pragma once
// Mean, sample standard deviation and range of a metric over runs (seeds,
// sequences), so that results carry their spread.

#include <cstddef>
#include <vector>

namespace cndt::eval {

struct Spread {
  size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;   ///< sample standard deviation (n - 1); 0 for n < 2
  double min = 0.0;
  double max = 0.0;
  double median = 0.0;
};

Spread spreadOf(const std::vector<double>& values);

}  // namespace cndt::eval
