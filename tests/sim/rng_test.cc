// Rng (xoshiro256** seeded by splitmix64): reproducible streams, state
// save/restore and the distributions the reset noise relies on.
#include "obspace/util/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace obspace {
namespace {

TEST(Rng, SeedIsSplitmix64) {
  // splitmix64 from state 0: the published first outputs.
  const Rng rng(0);
  EXPECT_EQ(rng.state()[0], 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(rng.state()[1], 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(rng.state()[2], 0x06C45D188009454FULL);
  EXPECT_EQ(rng.state()[3], 0xF88BB8A8724C81ECULL);
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferent) {
  Rng a(7), b(7), c(8);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const uint64_t x = a.Next();
    EXPECT_EQ(x, b.Next());
    differ += x != c.Next();
  }
  EXPECT_EQ(differ, 1000);
  // Re-seeding restarts the stream.
  Rng d(7);
  const uint64_t first = d.Next();
  d.Next();
  d.Seed(7);
  EXPECT_EQ(d.Next(), first);
}

TEST(Rng, StateSaveRestore) {
  Rng a(3);
  for (int i = 0; i < 17; ++i) a.Next();
  const Rng::State saved = a.state();
  std::vector<double> expected;
  for (int i = 0; i < 100; ++i) expected.push_back(a.Normal());
  Rng b(999);
  b.set_state(saved);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(b.Normal(), expected[i]) << i;
}

TEST(Rng, UniformInRangeAndMoments) {
  Rng rng(11);
  constexpr int kN = 100000;
  constexpr double kLo = -0.25, kHi = 0.75;
  double sum = 0.0, sq = 0.0, lo = 1.0, hi = -1.0;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.Uniform(kLo, kHi);
    ASSERT_GE(u, kLo);
    ASSERT_LT(u, kHi);
    sum += u;
    sq += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double mean = sum / kN;
  // U(a, b): mean (a+b)/2, variance (b-a)^2/12.
  EXPECT_NEAR(mean, (kLo + kHi) / 2, 0.005);
  EXPECT_NEAR(sq / kN - mean * mean, (kHi - kLo) * (kHi - kLo) / 12, 0.002);
  EXPECT_LT(lo, kLo + 1e-3);
  EXPECT_GT(hi, kHi - 1e-3);
  for (int i = 0; i < 1000; ++i) {
    const double u = rng.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(Rng, NormalMeanZeroStdOne) {
  Rng rng(5);
  constexpr int kN = 100000;
  double sum = 0.0, sq = 0.0;
  int within_one = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = rng.Normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sq += x * x;
    within_one += std::abs(x) < 1.0;
  }
  const double mean = sum / kN;
  EXPECT_NEAR(mean, 0.0, 0.015);  // ~5 standard errors
  EXPECT_NEAR(std::sqrt(sq / kN - mean * mean), 1.0, 0.015);
  EXPECT_NEAR(static_cast<double>(within_one) / kN, std::erf(1.0 / std::sqrt(2.0)), 0.01);
}

}  // namespace
}  // namespace obspace
