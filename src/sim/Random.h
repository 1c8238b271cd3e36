#pragma once
// Random numbers that are the same on every standard library: the engines'
// output sequences are fixed by the C++ standard but the distributions are
// not, so the distributions are written here.

#include <cmath>
#include <cstdint>
#include <random>

namespace cndt::sim {

/// SplitMix64's finaliser: a good 64-bit mix, used to derive seeds and as a
/// counter-based generator (one hash per draw, independent of draw order).
constexpr uint64_t mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
constexpr uint64_t mixSeed(uint64_t a, uint64_t b) { return mix64(a ^ mix64(b)); }

/// Uniform double in [0, 1) from the top 53 bits of a 64-bit word.
constexpr double unitFromBits(uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// Standard normal from two independent uniforms in [0, 1) (Box-Muller).
inline double normalFromUnits(double u1, double u2) {
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(6.283185307179586 * u2);
}

/// Sequential generator for scene generation.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  double uniform() { return unitFromBits(engine_()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Integer in [lo, hi].
  int uniformInt(int lo, int hi) {
    const int v = lo + static_cast<int>(uniform() * static_cast<double>(hi - lo + 1));
    return v > hi ? hi : v;
  }
  bool chance(double p) { return uniform() < p; }
  double normal() {
    const double u1 = uniform();
    return normalFromUnits(u1, uniform());
  }
  /// An independent generator for one part of the scene. Forks taken up
  /// front keep the parts apart: changing how many draws one part makes
  /// leaves the others as they were.
  Rng fork(uint64_t stream) { return Rng(mixSeed(engine_(), stream)); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace cndt::sim
