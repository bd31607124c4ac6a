#include "random.h"

#include <cmath>

namespace b747::aircraft {

std::uint64_t derive_seed(std::uint64_t run_seed, RandomStream stream) {
  std::uint64_t z = run_seed + static_cast<std::uint64_t>(stream) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

namespace {

// Uniform on [-1, 1) from the top 53 bits: every value is exactly representable.
double uniform_symmetric(std::mt19937_64& engine) {
  constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(engine() >> 11) * (2.0 * kTwoPowMinus53) - 1.0;
}

}  // namespace

std::array<double, 2> normal_pair(std::mt19937_64& engine) {
  for (;;) {
    const double x = uniform_symmetric(engine);
    const double y = uniform_symmetric(engine);
    const double s = x * x + y * y;
    if (s < 1.0 && s > 0.0) {
      const double factor = std::sqrt(-2.0 * std::log(s) / s);
      return {x * factor, y * factor};
    }
  }
}

}  // namespace b747::aircraft
