// neuroevo/vmath.hpp and simd.hpp: accuracy against glibc, bit-identical scalar and vector lanes, special values.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <vector>

#include "neuroevo/random.hpp"
#include "neuroevo/vmath.hpp"

using namespace neuroevo;

namespace {

// |a − b| in units in the last place of b.
double ulps(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0.0;
  if (a == b) return std::signbit(a) == std::signbit(b) ? 0.0 : std::numeric_limits<double>::infinity();
  const double ulp = std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / ulp;
}

struct Case {
  const char* name;
  double lo, hi;  // uniform on [lo, hi]; for lo > 0 with hi / lo > 1e3, uniform in the exponent (every binade)
  double (*ours)(const double&);
  double (*libm)(double);
  simd::Batch (*vector)(const simd::Batch&);
};

const std::vector<Case> kCases{
    {"sin", -10.0, 10.0, vm::sin<double>, [](double x) { return std::sin(x); }, vm::sin<simd::Batch>},
    {"cos", -10.0, 10.0, vm::cos<double>, [](double x) { return std::cos(x); }, vm::cos<simd::Batch>},
    {"sin", -1e6, 1e6, vm::sin<double>, [](double x) { return std::sin(x); }, vm::sin<simd::Batch>},
    {"cos", -1e6, 1e6, vm::cos<double>, [](double x) { return std::cos(x); }, vm::cos<simd::Batch>},
    {"exp", -745.0, 709.7, vm::exp<double>, [](double x) { return std::exp(x); }, vm::exp<simd::Batch>},
    {"exp", -2.0, 2.0, vm::exp<double>, [](double x) { return std::exp(x); }, vm::exp<simd::Batch>},
    {"log", 1e-300, 1e300, vm::log<double>, [](double x) { return std::log(x); }, vm::log<simd::Batch>},
    {"log", 0.0, 4.0, vm::log<double>, [](double x) { return std::log(x); }, vm::log<simd::Batch>},
    {"log", 1e-320, 1e-308, vm::log<double>, [](double x) { return std::log(x); }, vm::log<simd::Batch>},
    {"atan", -3.0, 3.0, vm::atan<double>, [](double x) { return std::atan(x); }, vm::atan<simd::Batch>},
    {"atan", 1e-300, 1e300, vm::atan<double>, [](double x) { return std::atan(x); }, vm::atan<simd::Batch>},
};

double sample(const Case& c, Rng& rng) {
  if (c.lo > 0.0 && c.hi / c.lo > 1e3) return std::exp(rng.uniform(std::log(c.lo), std::log(c.hi)));
  return rng.uniform(c.lo, c.hi);
}

}  // namespace

TEST(Vmath, WithinTwoUlpOfGlibcOnTheirDomains) {
  Rng rng(5);
  for (const auto& c : kCases) {
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
      const double x = sample(c, rng);
      worst = std::max(worst, ulps(c.ours(x), c.libm(x)));
    }
    EXPECT_LE(worst, 2.0) << c.name << " on [" << c.lo << ", " << c.hi << "]";
  }
}

TEST(Vmath, Atan2WithinTwoUlpOfGlibcInEveryQuadrantAndLanesEqualTheScalar) {
  Rng rng(9);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = rng.uniform(-20.0, 20.0), x = rng.uniform(-20.0, 20.0);
    worst = std::max(worst, ulps(vm::atan2(y, x), std::atan2(y, x)));
  }
  EXPECT_LE(worst, 2.0);
  // Axes and signed zeros as C's atan2.
  const double pi = std::acos(-1.0);
  EXPECT_EQ(vm::atan2(0.0, 1.0), 0.0);
  EXPECT_TRUE(std::signbit(vm::atan2(-0.0, 1.0)));
  EXPECT_EQ(vm::atan2(0.0, -1.0), pi);
  EXPECT_EQ(vm::atan2(-0.0, -1.0), -pi);
  EXPECT_EQ(vm::atan2(0.0, -0.0), pi);
  EXPECT_EQ(vm::atan2(2.0, 0.0), pi / 2);
  EXPECT_EQ(vm::atan2(-2.0, -0.0), -pi / 2);
  EXPECT_EQ(vm::atan2(1.0, 1.0), pi / 4);
  EXPECT_TRUE(std::isnan(vm::atan2(std::nan(""), 1.0)));
  // Every lane of the vector path equals the scalar function.
  for (int i = 0; i < 1000; ++i) {
    alignas(64) double ys[simd::kWidth], xs[simd::kWidth], out[simd::kWidth];
    for (std::size_t k = 0; k < simd::kWidth; ++k) {
      ys[k] = rng.uniform(-5.0, 5.0);
      xs[k] = k == 1 ? 0.0 : rng.uniform(-5.0, 5.0);
    }
    simd::store(out, vm::atan2(simd::load<simd::Batch>(ys), simd::load<simd::Batch>(xs)));
    for (std::size_t k = 0; k < simd::kWidth; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k]), std::bit_cast<std::uint64_t>(vm::atan2(ys[k], xs[k])));
  }
}

TEST(Vmath, EveryVectorLaneEqualsTheScalarFunctionBitForBit) {
  Rng rng(6);
  std::vector<double> in(simd::kWidth), out(simd::kWidth);
  const double specials[] = {0.0,
                             -0.0,
                             1e-310,
                             -1e-310,
                             1e6,
                             -1e6,
                             1.5e6,
                             710.0,
                             -746.0,
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  for (const auto& c : kCases) {
    for (int i = 0; i < 20000; ++i) {
      for (std::size_t k = 0; k < simd::kWidth; ++k)
        in[k] = (i + k) % 97 == 0 ? specials[(i + k) % std::size(specials)] : sample(c, rng);
      simd::store(out.data(), c.vector(simd::load<simd::Batch>(in.data())));
      for (std::size_t k = 0; k < simd::kWidth; ++k)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k]), std::bit_cast<std::uint64_t>(c.ours(in[k])))
            << c.name << "(" << in[k] << ") in lane " << k;
    }
  }
}

// exp takes a shorter form on [−708, 709] (vmath.hpp); it must give the general form's bits everywhere: random
// arguments over the whole domain and near 0, a few ulps around both ends of the short form's range and around every
// point where the reduction's k changes near its ends (x = (m + ½) ln 2), and the special values. (Registers: below.)
TEST(Vmath, ScalarExpShortFormGivesTheGeneralFormsBits) {
  auto same = [](double x) {
    return std::bit_cast<std::uint64_t>(vm::exp(x)) == std::bit_cast<std::uint64_t>(vm::detail::exp_any(x));
  };
  Rng rng(12);
  long checked = 0;
  for (int i = 0; i < 1000000; ++i) {
    for (const double x : {rng.uniform(-750.0, 712.0), rng.uniform(-3.0, 3.0), rng.uniform(-30.0, 30.0)}) {
      ASSERT_TRUE(same(x)) << x;
      ++checked;
    }
  }
  std::vector<double> edges = {-708.0, 709.0, 0.0, -0.0};
  for (int m = -1024; m <= -1015; ++m) edges.push_back((m + 0.5) * 0.6931471805599453);
  for (int m = 1015; m <= 1024; ++m) edges.push_back((m + 0.5) * 0.6931471805599453);
  for (const double e : edges) {
    double lo = e, hi = e;
    for (int u = 0; u < 64; ++u, lo = std::nextafter(lo, -1e9), hi = std::nextafter(hi, 1e9)) {
      ASSERT_TRUE(same(lo)) << lo;
      ASSERT_TRUE(same(hi)) << hi;
      checked += 2;
    }
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (const double x : {inf, -inf, std::numeric_limits<double>::quiet_NaN(), 1e-310, -1e-310, 745.0, -746.0})
    EXPECT_EQ(std::bit_cast<std::uint64_t>(vm::exp(x)), std::bit_cast<std::uint64_t>(vm::detail::exp_any(x))) << x;
  EXPECT_GT(checked, 3000000);
}

// A register takes the short form when all its lanes are in range, the general one otherwise: each lane must be the
// scalar exp's bits either way, in the widest register and in the narrower ones (simd::Batch2, simd::Batch4).
template <class B>
void expect_exp_lanes_equal_the_scalar(Rng& rng) {
  alignas(64) double in[B::size], out[B::size];
  for (int i = 0; i < 100000; ++i) {
    const bool wide = i % 3 == 0;  // some registers with lanes beyond the short form's range
    for (std::size_t k = 0; k < B::size; ++k) in[k] = wide ? rng.uniform(-760.0, 720.0) : rng.uniform(-40.0, 40.0);
    vm::exp(B::load_aligned(in)).store_aligned(out);
    for (std::size_t k = 0; k < B::size; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k]), std::bit_cast<std::uint64_t>(vm::exp(in[k])))
          << "exp(" << in[k] << ") in lane " << k << " of " << B::size;
  }
}
TEST(Vmath, ExpInEveryRegisterWidthEqualsTheScalarBitForBit) {
  Rng rng(13);
  expect_exp_lanes_equal_the_scalar<simd::Batch>(rng);
  expect_exp_lanes_equal_the_scalar<simd::Batch4>(rng);
  expect_exp_lanes_equal_the_scalar<simd::Batch2>(rng);
}

TEST(Vmath, DomainsAndSpecialValues) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(vm::sin(0.0), 0.0);
  EXPECT_TRUE(std::signbit(vm::sin(-0.0)));  // as glibc: sin(−0) = −0
  EXPECT_TRUE(std::signbit(vm::sin(-1e-300)));
  EXPECT_EQ(vm::cos(0.0), 1.0);
  EXPECT_NEAR(vm::sin(1e6), std::sin(1e6), 1e-15);
  EXPECT_TRUE(std::isnan(vm::sin(1.000001e6)));  // outside the reduction's domain
  EXPECT_TRUE(std::isnan(vm::cos(inf)));
  EXPECT_TRUE(std::isnan(vm::cos(std::nan(""))));
  EXPECT_EQ(vm::exp(0.0), 1.0);
  EXPECT_EQ(vm::exp(709.79), inf);
  EXPECT_EQ(vm::exp(-inf), 0.0);
  EXPECT_EQ(vm::exp(-745.2), 0.0);
  EXPECT_EQ(vm::exp(-745.1), std::exp(-745.1));  // the smallest subnormal
  EXPECT_EQ(vm::exp(inf), inf);
  EXPECT_EQ(vm::log(1.0), 0.0);
  EXPECT_EQ(vm::log(0.0), -inf);
  EXPECT_EQ(vm::log(inf), inf);
  EXPECT_TRUE(std::isnan(vm::log(-1.0)));
  EXPECT_EQ(vm::log(5e-324), std::log(5e-324));
  // sin(k·π/2) lands on the right quadrant for many k.
  for (int k = -40; k <= 40; ++k) {
    const double x = k * (std::acos(-1.0) / 2.0);
    EXPECT_NEAR(vm::sin(x), std::sin(x), 1e-15) << k;
    EXPECT_NEAR(vm::cos(x), std::cos(x), 1e-15) << k;
  }
}

TEST(Simd, HelpersAgreeOnSignedZerosAndNaNs) {
  // neg flips the sign bit on both paths (−0 stays distinct from +0); min/max share one NaN rule.
  const simd::Batch z(0.0);
  std::vector<double> out(simd::kWidth);
  simd::store(out.data(), simd::neg(z));
  EXPECT_TRUE(std::signbit(out[0]));
  EXPECT_TRUE(std::signbit(simd::neg(0.0)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  simd::store(out.data(), simd::min(simd::Batch(nan), simd::Batch(1.0)));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(out[0]), std::bit_cast<std::uint64_t>(simd::min(nan, 1.0)));
  simd::store(out.data(), simd::max(simd::Batch(1.0), simd::Batch(nan)));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(out[0]), std::bit_cast<std::uint64_t>(simd::max(1.0, nan)));
  EXPECT_EQ(simd::floor(-2.5), -3.0);
  EXPECT_EQ(simd::floor(2.0), 2.0);
  EXPECT_EQ(simd::round_even(2.5), 2.0);
  EXPECT_FALSE(simd::is_finite(std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(simd::is_finite(1e308));
}
