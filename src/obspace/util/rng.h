// A small, explicit, serializable random number generator (xoshiro256**).
//
// std::mt19937 + std::*_distribution are implementation-defined and carry
// hidden state; this generator's whole state is four words, so it can be
// saved in checkpoints and env snapshots and gives the same stream on every
// platform.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace obspace {

class Rng {
 public:
  using State = std::array<uint64_t, 4>;

  explicit Rng(uint64_t seed = 0) { Seed(seed); }

  // Re-seeds from one 64-bit value through splitmix64 (never an all-zero state).
  void Seed(uint64_t seed) {
    uint64_t x = seed;
    for (auto& w : s_) {
      x += 0x9E3779B97F4A7C15ULL;
      uint64_t z = x;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      w = z ^ (z >> 31);
    }
  }

  // Next raw 64-bit value.
  uint64_t Next() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  // Uniform double in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

  // Uniform double in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

  // Standard normal by Box-Muller (no cached second value, so the state stays
  // exactly the four words).
  double Normal() {
    double u1 = Uniform01();
    while (u1 <= 0.0) u1 = Uniform01();
    const double u2 = Uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

  const State& state() const { return s_; }
  void set_state(const State& s) { s_ = s; }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  State s_{};
};

// A generator state as the four int64 words a checkpoint stores, and back
// (throws std::out_of_range for fewer than four words).
inline std::vector<int64_t> RngWords(const Rng::State& s) { return std::vector<int64_t>(s.begin(), s.end()); }
inline Rng::State RngFromWords(const std::vector<int64_t>& v) {
  Rng::State s{};
  for (size_t i = 0; i < s.size(); ++i) s[i] = static_cast<uint64_t>(v.at(i));
  return s;
}

}  // namespace obspace
