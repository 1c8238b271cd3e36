#pragma once
// Adds the wall time of a scope to a field of ScanUpdateStats: the update's
// pipeline reads as its steps, with the timing beside them.

#include <chrono>

namespace cndt::detail {

class StageTimer {
 public:
  explicit StageTimer(double& seconds) : seconds_(seconds), start_(Clock::now()) {}
  ~StageTimer() { seconds_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  double& seconds_;
  Clock::time_point start_;
};

}  // namespace cndt::detail
