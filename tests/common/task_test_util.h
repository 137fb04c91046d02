// Small helpers shared by the task and env tests.
#pragma once

#include <numbers>
#include <vector>

#include "obspace/util/rng.h"

namespace obspace {

// Capsule volume: cylinder of length `len` plus a sphere of radius r.
inline double CapsuleVolume(double r, double len) {
  return std::numbers::pi * r * r * len + 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// n actions uniform in [lo, hi).
inline std::vector<float> RandomAction(Rng& rng, int n, double lo, double hi) {
  std::vector<float> a(n);
  for (float& v : a) v = static_cast<float>(rng.Uniform(lo, hi));
  return a;
}

// Sum of squares in double, as the control costs are computed.
inline double SumSquares(const std::vector<float>& a) {
  double s = 0.0;
  for (float v : a) s += static_cast<double>(v) * v;
  return s;
}

}  // namespace obspace
