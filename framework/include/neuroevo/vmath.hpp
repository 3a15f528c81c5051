#pragma once
// sin, cos, exp and log for the lockstep kernels, written once for the scalar reference (double) and the vector path
// (simd::Batch) from the primitives of neuroevo/simd.hpp, so both give the same bits on every lane (docs/design.md §8).
//
// The algorithms are the classic fdlibm ones (Sun Microsystems, 1993): Cody–Waite reduction and minimax
// polynomials on a reduced interval. Accuracy against glibc is checked in tests/test_vmath.cpp (within 2 ulp on the
// ranges below). Domains:
//   sin, cos, sincos  |x| ≤ 1e6 rad; beyond that (and for ±inf, NaN) the result is NaN
//   exp               overflow to +inf above 709.78, 0 below −745.13 (subnormal results in between)
//   log               x > 0 (subnormals included); log(0) = −inf, log(+inf) = +inf, NaN for x < 0 or NaN
//   atan              every finite x; atan2(y, x) every finite y, x (atan2(±0, +0) = ±0, atan2(±0, −0) = ±π); NaN in,
//                     NaN out
#include <limits>
#include <type_traits>

#include "neuroevo/simd.hpp"

namespace neuroevo::vm {

using simd::select;

// sin(x) and cos(x) of one argument reduction.
template <class V>
void sincos(const V& x, V& sin_out, V& cos_out) {
  // x = k·π/2 + r with |r| ≤ π/4 (+ rounding); π/2 in three parts, the first two with 33 significant bits so that
  // k·part is exact for |k| < 2^20.
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00;
  constexpr double kPio2_2 = 6.07710050630396597660e-11;
  constexpr double kPio2_2t = 2.02226624879595063154e-21;
  constexpr double kRound = 6755399441055744.0;  // 1.5·2^52: k = (x·2/π + kRound) − kRound rounds to even
  using B = simd::BitsOf<V>;
  const auto in_domain = simd::abs(x) <= V(1e6);
  const V xs = select(in_domain, x, V(0.0));
  const V shifted = xs * V(kTwoOverPi) + V(kRound);
  const V k = shifted - V(kRound);
  const V r = ((xs - k * V(kPio2_1)) - k * V(kPio2_2)) - k * V(kPio2_2t);

  // fdlibm __kernel_sin / __kernel_cos on [−π/4, π/4].
  const V z = r * r;
  const V ps = V(8.33333333332248946124e-03) +
               z * (V(-1.98412698298579493134e-04) +
                    z * (V(2.75573137070700676789e-06) +
                         z * (V(-2.50507602534068634195e-08) + z * V(1.58969099521155010221e-10))));
  const V s = r + (z * r) * (V(-1.66666666666666324348e-01) + z * ps);
  const V pc = z * (V(4.16666666666666019037e-02) +
                    z * (V(-1.38888888888741095749e-03) +
                         z * (V(2.48015872894767294178e-05) +
                              z * (V(-2.75573143513906633035e-07) +
                                   z * (V(2.08757232129817482790e-09) + z * V(-1.13596475577881948265e-11))))));
  const V hz = V(0.5) * z;
  const V w = V(1.0) - hz;
  const V c = w + (((V(1.0) - w) - hz) + z * pc);

  // Quadrant q = k mod 4, read from the low bits of `shifted` (whose mantissa holds 2^51 + k): (sin, cos) = (s, c),
  // (c, −s), (−s, −c), (−c, s). The sign flips are XORs of the sign bit, as simd::neg is.
  const B q = simd::to_bits(shifted) & B(3);
  const auto odd = simd::from_bits(simd::shift_left_62(q & B(1))) > V(1.0);  // bit 62 alone is 2.0
  const V sv = select(odd, c, s);
  const V cv = select(odd, s, c);
  const B sin_sign = simd::shift_left_62(q & B(2));                             // q ≥ 2
  const B cos_sign = simd::shift_left_63((q ^ simd::shift_right_1(q)) & B(1));  // q = 1 or 2
  const V nan(std::numeric_limits<double>::quiet_NaN());
  // sin(±0) = ±0 (the polynomial's z·r term would turn −0 into +0).
  sin_out = select(in_domain, select(x == V(0.0), x, simd::from_bits(simd::to_bits(sv) ^ sin_sign)), nan);
  cos_out = select(in_domain, simd::from_bits(simd::to_bits(cv) ^ cos_sign), nan);
}

template <class V>
V sin(const V& x) {
  V s, c;
  sincos(x, s, c);
  return s;
}

template <class V>
V cos(const V& x) {
  V s, c;
  sincos(x, s, c);
  return c;
}

namespace detail {

// 2^n for integer-valued n in [−1022, 1023]: n + 1023 placed in the exponent field.
template <class V>
V pow2(const V& n) {
  // 2^52 + 1023 + n holds 1023 + n in its low mantissa bits; shifting left by 52 moves them into the exponent.
  const V t = n + V(4503599627370496.0 + 1023.0);
  return simd::from_bits(simd::shift_left_52(simd::to_bits(t)));
}

inline constexpr double kExpInvLn2 = 1.44269504088896338700e+00;
inline constexpr double kExpLn2Hi = 6.93147180369123816490e-01;
inline constexpr double kExpLn2Lo = 1.90821492927058770002e-10;

// exp(xc) = y·2^k: k = round(xc / ln 2), y = e^r on the reduced argument r (fdlibm's rational form).
template <class V>
V exp_reduced(const V& xc, V& k) {
  k = simd::round_even(xc * V(kExpInvLn2));
  const V hi = xc - k * V(kExpLn2Hi);
  const V lo = k * V(kExpLn2Lo);
  const V r = hi - lo;
  const V t = r * r;
  const V c = r - t * (V(1.66666666666666019037e-01) +
                       t * (V(-2.77777777770155933842e-03) +
                            t * (V(6.61375632143793436117e-05) +
                                 t * (V(-1.65339022054652515390e-06) + t * V(4.13813679705723846039e-08)))));
  return V(1.0) - ((lo - (r * c) / (V(2.0) - c)) - hi);
}

template <class V>
V exp_any(const V& x) {
  const V xc = simd::min(simd::max(x, V(-746.0)), V(710.0));  // keeps k in range; NaN stays NaN
  V k;
  const V y = exp_reduced(xc, k);
  // y·2^k in two factors so that each is a normal number (k from −1077 to 1024).
  const V k1 = simd::floor(k * V(0.5));
  const V scaled = (y * pow2(k1)) * pow2(k - k1);
  const V inf(std::numeric_limits<double>::infinity());
  return select(x > V(709.782712893383973096), inf, select(x < V(-745.133219101941108420), V(0.0), scaled));
}

}  // namespace detail

// The same bits with less work where the work cannot change a bit: for x in [−708, 709] the clamp and the range
// selections keep x and the scaled result, k lies in [−1021, 1023], and y ∈ [0.7, 1.42] times 2^k is a normal number,
// so y · 2^k1 · 2^(k − k1) is exactly y · 2^k, one multiplication. A register takes that form when all its lanes are
// in the range. (The NEAT sigmoid's exp is on the critical path of every one-lane decision.) tests/test_vmath.cpp
// compares both forms.
template <class V>
[[gnu::always_inline]] inline V exp(const V& x) {  // inline in the sigmoid: it is on every decision's path
  bool short_form = false;
  if constexpr (std::is_same_v<V, double>) {
    short_form = x >= -708.0 && x <= 709.0;
  } else {
    short_form = xsimd::all((x >= V(-708.0)) & (x <= V(709.0)));
  }
  if (!short_form) return detail::exp_any(x);
  V k(0.0);
  const V y = detail::exp_reduced(x, k);
  return y * detail::pow2(k);
}

template <class V>
V log(const V& x) {
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  using B = simd::BitsOf<V>;
  // Subnormals are scaled into the normal range first.
  const auto tiny = x < V(2.2250738585072014e-308);
  const V xn = select(tiny, x * V(18014398509481984.0), x);  // × 2^54
  const B bits = simd::to_bits(xn);
  // Exponent field as a double: 2^52 + field, minus 2^52.
  const V field = simd::from_bits(simd::shift_right_52(bits) | B(0x4330000000000000ULL)) - V(4503599627370496.0);
  V k = field - select(tiny, V(1023.0 + 54.0), V(1023.0));
  V m = simd::from_bits((bits & B(0x000fffffffffffffULL)) | B(0x3ff0000000000000ULL));  // in [1, 2)
  const auto high = m > V(1.41421356237309504880);
  m = select(high, m * V(0.5), m);
  k = select(high, k + V(1.0), k);
  const V f = m - V(1.0);
  // fdlibm __ieee754_log on [√2/2, √2].
  const V s = f / (V(2.0) + f);
  const V z = s * s;
  const V w = z * z;
  const V t1 = w * (V(3.999999999940941908e-01) + w * (V(2.222219843214978396e-01) + w * V(1.531383769920937332e-01)));
  const V t2 =
      z * (V(6.666666666666735130e-01) +
           w * (V(2.857142874366239149e-01) + w * (V(1.818357216161805012e-01) + w * V(1.479819860511658591e-01))));
  const V rr = t2 + t1;
  const V hfsq = V(0.5) * f * f;
  const V result = k * V(kLn2Hi) - ((hfsq - (s * (hfsq + rr) + k * V(kLn2Lo))) - f);
  const V inf(std::numeric_limits<double>::infinity());
  const V nan(std::numeric_limits<double>::quiet_NaN());
  V out = select(x == V(0.0), V(-std::numeric_limits<double>::infinity()), result);
  out = select(x == inf, inf, out);
  return select(simd::either(x < V(0.0), simd::is_nan(x)), nan, out);
}

// atan(x): fdlibm s_atan.c's reduction to one of five intervals and its minimax polynomial (constants from there).
template <class V>
V atan(const V& x) {
  constexpr double hi[4] = {4.63647609000806093515e-01, 7.85398163397448278999e-01, 9.82793723247329054082e-01,
                            1.57079632679489655800e+00};  // atan(1/2), atan(1), atan(3/2), atan(inf): high parts
  constexpr double lo[4] = {2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17,
                            6.12323399573676603587e-17};
  constexpr double aT[11] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                             -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                             6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                             -3.65315727442169155270e-02, 1.62858201153657823623e-02};
  const V ax = simd::abs(x);
  const auto r0 = ax >= V(7.0 / 16.0), r1 = ax >= V(11.0 / 16.0), r2 = ax >= V(19.0 / 16.0), r3 = ax >= V(39.0 / 16.0);
  // t = (ax − c) / (1 + c·ax) for c = 1/2, 1, 3/2, and −1/ax beyond 39/16, as fdlibm writes each.
  V num = select(r0, V(2.0) * ax - V(1.0), ax);
  V den = select(r0, V(2.0) + ax, V(1.0));
  num = select(r1, ax - V(1.0), num);
  den = select(r1, ax + V(1.0), den);
  num = select(r2, ax - V(1.5), num);
  den = select(r2, V(1.0) + V(1.5) * ax, den);
  num = select(r3, V(-1.0), num);
  den = select(r3, ax, den);
  const V t = num / den;
  const V z = t * t;
  const V w = z * z;
  const V s1 = z * (V(aT[0]) + w * (V(aT[2]) + w * (V(aT[4]) + w * (V(aT[6]) + w * (V(aT[8]) + w * V(aT[10]))))));
  const V s2 = w * (V(aT[1]) + w * (V(aT[3]) + w * (V(aT[5]) + w * (V(aT[7]) + w * V(aT[9])))));
  V h = select(r0, V(hi[0]), V(0.0));
  V l = select(r0, V(lo[0]), V(0.0));
  h = select(r1, V(hi[1]), h);
  l = select(r1, V(lo[1]), l);
  h = select(r2, V(hi[2]), h);
  l = select(r2, V(lo[2]), l);
  h = select(r3, V(hi[3]), h);
  l = select(r3, V(lo[3]), l);
  const V small = t - t * (s1 + s2);
  const V reduced = h - ((t * (s1 + s2) - l) - t);
  const V a = select(r0, reduced, small);
  return select(x < V(0.0), simd::neg(a), select(x == V(0.0), x, a));  // keeps the sign of ±0
}

// atan2(y, x), the angle of (x, y) in [−π, π]: atan(|y / x|) placed in the quadrant as fdlibm e_atan2.c does.
template <class V>
V atan2(const V& y, const V& x) {
  constexpr double pi = 3.1415926535897931160E+00, pi_lo = 1.2246467991473531772E-16;
  const V z = vm::atan(simd::abs(y) / simd::abs(x));  // qualified: ADL would find xsimd::atan for a Batch
  // Sign bits (−0 counts as negative: 1 / −0 = −inf).
  const auto y_neg_mask = simd::either(y < V(0.0), simd::both(y == V(0.0), V(1.0) / y < V(0.0)));
  const auto x_neg_mask = simd::either(x < V(0.0), simd::both(x == V(0.0), V(1.0) / x < V(0.0)));
  const V left = V(pi) - (z - V(pi_lo));  // x < 0
  V a = select(x_neg_mask, left, z);
  // y = ±0: 0 to the right (x ≥ +0), π to the left (x ≤ −0); x = ±0 with y ≠ 0: π/2.
  a = select(y == V(0.0), select(x_neg_mask, V(pi), V(0.0)), a);
  a = select(simd::both(x == V(0.0), simd::negate(y == V(0.0))), V(1.57079632679489655800e+00), a);
  const V nan(std::numeric_limits<double>::quiet_NaN());
  a = select(simd::either(simd::is_nan(x), simd::is_nan(y)), nan, a);
  return select(y_neg_mask, simd::neg(a), a);
}

}  // namespace neuroevo::vm
