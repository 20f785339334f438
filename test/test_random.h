// Random numbers for the tests that must give the same sequence with every standard library
// (std:: distributions differ between implementations; the raw mt19937_64 engine does not).
#ifndef DDT_TEST_RANDOM_H
#define DDT_TEST_RANDOM_H

#include <cmath>
#include <cstdint>
#include <random>

class Portable_rng {
  std::mt19937_64 engine_;

public:
  explicit Portable_rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (double(engine_() >> 11) * 0x1.0p-53);
  }
  int integer(int lo, int hi) { return lo + int(engine_() % std::uint64_t(hi - lo + 1)); }
  /// A multiple of 2^-bits in [lo, hi].
  double dyadic(double lo, double hi, int bits) {
    return std::round(uniform(lo, hi) * std::ldexp(1.0, bits)) * std::ldexp(1.0, -bits);
  }
};

#endif
