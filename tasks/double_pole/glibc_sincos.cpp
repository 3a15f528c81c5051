#include "double_pole/glibc_sincos.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace neuroevo::double_pole::glibc {

// Arguments that reach every branch of the replica and both sides of every threshold: per table entry i, 16 points
// across [i/128 − 1/256, i/128 + 1/256] (the arguments that use entry i) and the two rounding boundaries (i ± ½)/128
// ± 1 ulp; the thresholds 2^-27, 2^-26, 0.126 and 0.85546875 ± 4 ulp; a geometric sweep of the Taylor branch; ±0 and
// the smallest normal and subnormal; each with both signs.
std::vector<double> check_arguments() {
  std::vector<double> xs;
  auto around = [&](double x, int ulps) {
    double lo = x, hi = x;
    xs.push_back(x);
    for (int k = 0; k < ulps; ++k) {
      lo = std::nextafter(lo, 0.0);
      hi = std::nextafter(hi, 1.0);
      xs.push_back(lo);
      xs.push_back(hi);
    }
  };
  for (int i = 0; i < 110; ++i) {
    for (int j = -8; j < 8; ++j) xs.push_back((i + (j + 0.5) / 16.0) / 128.0);
    around((i + 0.5) / 128.0, 1);
  }
  for (const double t : {kCosTiny, kSinTiny, kTaylorBelow, kTableBelow}) around(t, 4);
  for (double x = kSinTiny; x < kTableBelow; x *= 1.01) xs.push_back(x);
  for (const double x : {0.0, std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min()})
    xs.push_back(x);
  const std::size_t n = xs.size();
  for (std::size_t k = 0; k < n; ++k) xs.push_back(-xs[k]);
  std::erase_if(xs, [](double x) { return !(std::abs(x) < kTableBelow); });
  return xs;
}

namespace {
// The replica at the lane type V against std::sin and std::cos on every check argument.
template <class V>
bool matches_at() {
  const std::vector<double> xs = check_arguments();
  constexpr std::size_t w = V::size;
  alignas(V::arch_type::alignment()) double in[w], s[w], c[w];
  for (std::size_t at = 0; at < xs.size(); at += w) {
    for (std::size_t k = 0; k < w; ++k) in[k] = xs[std::min(at + k, xs.size() - 1)];
    V sb, cb;
    replica(V::load_aligned(in), sb, cb);
    sb.store_aligned(s);
    cb.store_aligned(c);
    for (std::size_t k = 0; k < w; ++k)
      if (simd::to_bits(s[k]) != simd::to_bits(std::sin(in[k])) ||
          simd::to_bits(c[k]) != simd::to_bits(std::cos(in[k])))
        return false;
  }
  return true;
}
}  // namespace

// Every register width the pole runs: the widest and the narrower ones of a chunk of a few lanes.
bool matches_libm() {
  static const bool ok = matches_at<simd::Batch>() && matches_at<simd::Batch4>() && matches_at<simd::Batch2>();
  return ok;
}

}  // namespace neuroevo::double_pole::glibc
