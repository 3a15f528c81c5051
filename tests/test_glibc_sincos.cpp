// The double pole's vectorised sin and cos (tasks/double_pole/glibc_sincos.hpp) against glibc's std::sin and std::cos,
// bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "double_pole/double_pole_kernel.hpp"
#include "double_pole/glibc_sincos.hpp"

namespace {

using neuroevo::simd::Batch;
using neuroevo::simd::kWidth;
using neuroevo::simd::to_bits;
namespace glibc = neuroevo::double_pole::glibc;

// Counts the arguments of xs whose replica in registers of type B differs from std::sin or std::cos in any bit.
template <class B = Batch>
std::size_t vector_mismatches(const std::vector<double>& xs) {
  constexpr std::size_t w = B::size;
  std::size_t bad = 0;
  alignas(64) double in[w], s[w], c[w];
  for (std::size_t at = 0; at + w <= xs.size(); at += w) {
    for (std::size_t k = 0; k < w; ++k) in[k] = xs[at + k];
    B sb, cb;
    glibc::replica(B::load_aligned(in), sb, cb);
    sb.store_aligned(s);
    cb.store_aligned(c);
    for (std::size_t k = 0; k < w; ++k)
      bad += static_cast<std::size_t>(to_bits(s[k]) != to_bits(std::sin(in[k])) ||
                                      to_bits(c[k]) != to_bits(std::cos(in[k])));
  }
  return bad;
}

#ifdef __FMA__
constexpr bool kFusedHardware = true;
#else
constexpr bool kFusedHardware = false;
#endif

TEST(GlibcSinCos, TheReplicaReproducesThisMachinesLibm) {
  if (!kFusedHardware) GTEST_SKIP() << "built without FMA: glibc runs its non-FMA variant, which the replica is not";
  EXPECT_TRUE(glibc::matches_libm());
  EXPECT_EQ(glibc::check_arguments().size(), 7836U);  // the count the header states
}

TEST(GlibcSinCos, ScalarReplicaEqualsLibmOnTheCheckArguments) {
  if (!kFusedHardware) GTEST_SKIP() << "built without FMA";
  std::size_t bad = 0;
  for (const double x : glibc::check_arguments()) {
    double s = 0.0, c = 0.0;
    glibc::replica(x, s, c);
    bad += static_cast<std::size_t>(to_bits(s) != to_bits(std::sin(x)) || to_bits(c) != to_bits(std::cos(x)));
  }
  EXPECT_EQ(bad, 0U);
}

// Millions of arguments the check never saw: uniform over the branch, and log-uniform magnitudes down to 1e-9 (the
// Taylor branch and the small table entries), both signs.
TEST(GlibcSinCos, VectorReplicaEqualsLibmOnMillionsOfArguments) {
  if (!kFusedHardware) GTEST_SKIP() << "built without FMA";
#ifdef NDEBUG
  constexpr std::size_t kCount = 10'000'000;
#else
  constexpr std::size_t kCount = 400'000;  // the unoptimised sanitizer build
#endif
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> uniform(-glibc::kTableBelow, glibc::kTableBelow);
  std::uniform_real_distribution<double> exponent(std::log(1e-9), std::log(glibc::kTableBelow));
  std::vector<double> xs(kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    double x = (i % 2 == 0) ? uniform(rng) : std::exp(exponent(rng)) * ((i % 4 == 1) ? 1.0 : -1.0);
    if (!(std::abs(x) < glibc::kTableBelow)) x = 0.5;
    xs[i] = x;
  }
  EXPECT_EQ(vector_mismatches(xs), 0U);
  // The narrower registers a chunk of a few lanes takes (simd::Batch2, simd::Batch4), on a tenth of them.
  xs.resize(kCount / 10);
  EXPECT_EQ(vector_mismatches<neuroevo::simd::Batch2>(xs), 0U);
  EXPECT_EQ(vector_mismatches<neuroevo::simd::Batch4>(xs), 0U);
}

// The pole's sin_cos takes libm lane by lane for the arguments outside the table's branch, and reads only live lanes.
TEST(GlibcSinCos, ThePolesSinCosHandsArgumentsBeyondTheBranchToLibm) {
  const double beyond[] = {0.85546875,
                           -0.9,
                           1.0,
                           3.0,
                           -100.0,
                           1e300,
                           std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  alignas(64) double in[kWidth], s[kWidth], c[kWidth];
  for (const double b : beyond) {
    for (std::size_t k = 0; k < kWidth; ++k) in[k] = (k % 2 == 0) ? b : 0.01 * static_cast<double>(k) - 0.03;
    Batch sb, cb;
    neuroevo::double_pole::kernel::sin_cos(Batch::load_aligned(in), sb, cb);
    sb.store_aligned(s);
    cb.store_aligned(c);
    for (std::size_t k = 0; k < kWidth; ++k) {
      EXPECT_EQ(to_bits(s[k]), to_bits(std::sin(in[k]))) << "sin(" << in[k] << ")";
      EXPECT_EQ(to_bits(c[k]), to_bits(std::cos(in[k]))) << "cos(" << in[k] << ")";
    }
  }
}

}  // namespace
