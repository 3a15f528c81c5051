#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "neuroevo/random.hpp"

using neuroevo::Rng;

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differ += x != c.next() ? 1 : 0;
  }
  EXPECT_EQ(differ, 100);
}

TEST(Rng, StreamsDependOnEveryKey) {
  using neuroevo::tag;
  const auto first = [](Rng r) { return r.next(); };
  const auto base = first(Rng::stream(7, {tag("x"), 3, 4}));
  EXPECT_EQ(base, first(Rng::stream(7, {tag("x"), 3, 4})));
  EXPECT_NE(base, first(Rng::stream(8, {tag("x"), 3, 4})));
  EXPECT_NE(base, first(Rng::stream(7, {tag("y"), 3, 4})));
  EXPECT_NE(base, first(Rng::stream(7, {tag("x"), 4, 3})));
  EXPECT_NE(base, first(Rng::stream(7, {tag("x"), 3})));
}

TEST(Rng, BelowIsUniform) {
  // Chi-square over 10 cells with 100 000 draws: 9 degrees of freedom, 27.9 is the 0.1 % critical value.
  Rng rng(1);
  std::array<int, 10> count{};
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i) ++count[rng.below(10)];
  double chi2 = 0.0;
  for (int c : count) chi2 += (c - n / 10.0) * (c - n / 10.0) / (n / 10.0);
  EXPECT_LT(chi2, 27.9);
}

TEST(Rng, UniformNormalAndBernoulliMoments) {
  Rng rng(2);
  constexpr int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
    hits += rng.bernoulli(0.3) ? 1 : 0;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);                         // σ of the mean: 0.29/√n ≈ 0.0006
  EXPECT_NEAR(sn / n, 0.0, 0.01);                          // σ ≈ 0.0022
  EXPECT_NEAR(sn2 / n, 1.0, 0.02);                         // σ ≈ 0.0032
  EXPECT_NEAR(static_cast<double>(hits) / n, 0.3, 0.005);  // σ ≈ 0.001
}

TEST(Rng, BetweenCoversInclusiveRange) {
  Rng rng(3);
  std::array<int, 5> seen{};
  for (int i = 0; i < 1000; ++i) {
    const auto v = rng.between(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
    ++seen[static_cast<std::size_t>(v + 2)];
  }
  for (int s : seen) EXPECT_GT(s, 150);
}
