#pragma once
// Lane-generic arithmetic for the lockstep kernels (docs/design.md §8, docs/performance.md).
//
// A kernel is written once as a template over its value type V and instantiated twice: V = double is the scalar
// reference, V = simd::Batch (xsimd, as many doubles as the target's widest vector register) is the vectorised path.
// Both execute the same sequence of IEEE-754 additions, multiplications, divisions, comparisons and selections on
// each lane, and floating-point contraction is off (-ffp-contract=off) and no fused multiply-add is ever requested,
// so a lane's result is bit-identical whichever path, lane position, batch width or instruction set computes it.
//
// Transcendental functions come from neuroevo/vmath.hpp, built from the same primitives; nothing here calls libm.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <xsimd/xsimd.hpp>

namespace neuroevo::simd {

using Batch = xsimd::batch<double>;
using Mask = xsimd::batch_bool<double>;
using Bits = xsimd::batch<std::uint64_t>;
// Lanes per vector register on this build (2 with SSE2, 4 with AVX2, 8 with AVX-512).
inline constexpr std::size_t kWidth = Batch::size;

template <class V>
struct Lane;
template <>
struct Lane<double> {
  using mask = bool;
  using bits = std::uint64_t;
};
template <>
struct Lane<Batch> {
  using mask = Mask;
  using bits = Bits;
};
template <class V>
using MaskOf = typename Lane<V>::mask;
template <class V>
using BitsOf = typename Lane<V>::bits;

// Selection and mask logic.
inline double select(bool m, double a, double b) {
  return m ? a : b;
}
inline Batch select(const Mask& m, const Batch& a, const Batch& b) {
  return xsimd::select(m, a, b);
}
inline bool both(bool a, bool b) {
  return a && b;
}
inline Mask both(const Mask& a, const Mask& b) {
  return a & b;
}
inline bool either(bool a, bool b) {
  return a || b;
}
inline Mask either(const Mask& a, const Mask& b) {
  return a | b;
}
inline bool negate(bool a) {
  return !a;
}
inline Mask negate(const Mask& a) {
  return ~a;
}
inline bool any(bool a) {
  return a;
}
inline bool any(const Mask& a) {
  return xsimd::any(a);
}

// NaN test. (Not `x != x`: xsimd 8.1's AVX and AVX-512 != are ordered comparisons, false for NaN, unlike C++ and
// SSE2.) Kernels compare with ==, <, <=, >, >= only, which are ordered on every path.
template <class V>
MaskOf<V> is_nan(const V& x) {
  return negate(x == x);
}

// Bit patterns.
inline std::uint64_t to_bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}
inline Bits to_bits(const Batch& x) {
  return xsimd::bitwise_cast<Bits>(x);
}
inline double from_bits(std::uint64_t b) {
  return std::bit_cast<double>(b);
}
inline Batch from_bits(const Bits& b) {
  return xsimd::bitwise_cast<Batch>(b);
}

// −x by flipping the sign bit (xsimd 8.1's AVX-512 negation computes 0 − x, which turns −0 into +0).
inline double neg(double x) {
  return -x;
}
inline Batch neg(const Batch& x) {
  return from_bits(to_bits(x) ^ Bits(1ULL << 63));
}

// The magnitude of a with the sign of x (IEEE copysign), exact.
inline double copy_sign(double a, double x) {
  return std::copysign(a, x);
}
inline Batch copy_sign(const Batch& a, const Batch& x) {
  const Bits sign(1ULL << 63);
  return from_bits((to_bits(a) & ~sign) | (to_bits(x) & sign));
}

// |x|, exact.
inline double abs(double x) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & ~(1ULL << 63));
}
inline Batch abs(const Batch& x) {
  return xsimd::abs(x);
}
// min/max with one NaN rule for both paths: min(a, b) = b < a ? b : a.
// Square root, correctly rounded (IEEE 754), so the same bits on both paths. The vector path takes each lane's
// std::sqrt (GCC 12 warns falsely inside its own _mm512_sqrt_pd under -Werror).
inline double sqrt(double x) {
  return std::sqrt(x);
}
inline Batch sqrt(const Batch& x) {
  alignas(Batch::arch_type::alignment()) double v[Batch::size];
  x.store_aligned(v);
  for (double& e : v) e = std::sqrt(e);
  return Batch::load_aligned(v);
}
template <class V>
V min(const V& a, const V& b) {
  return select(b < a, b, a);
}
template <class V>
V max(const V& a, const V& b) {
  return select(a < b, b, a);
}
// Round to the nearest integer, ties to even, for |x| < 2^51 (the classic add-and-subtract of 1.5·2^52).
template <class V>
V round_even(const V& x) {
  const V magic(6755399441055744.0);
  return (x + magic) - magic;
}
// floor(x) for |x| < 2^51 (floor(−0) is +0 on both paths).
template <class V>
V floor(const V& x) {
  const V r = round_even(x);
  return select(x < r, r - V(1.0), r);
}
// 1 for finite values, 0 for ±inf and NaN (x − x is 0 exactly when x is finite).
template <class V>
MaskOf<V> is_finite(const V& x) {
  return (x - x) == V(0.0);
}

// Shifts of bit patterns by 52 (the width of a double's mantissa field), and the few others the kernels need. The batch
// form shifts by a vector of counts: GCC 12's immediate-count AVX-512 shift intrinsics trip -Wuninitialized inside its
// own headers (GCC PR 105593).
inline std::uint64_t shift_left_2(std::uint64_t b) {
  return b << 2;
}
inline Bits shift_left_2(const Bits& b) {
  return b << Bits(2);
}
inline std::uint64_t shift_left_52(std::uint64_t b) {
  return b << 52;
}
inline Bits shift_left_52(const Bits& b) {
  return b << Bits(52);
}
inline std::uint64_t shift_left_62(std::uint64_t b) {
  return b << 62;
}
inline Bits shift_left_62(const Bits& b) {
  return b << Bits(62);
}
inline std::uint64_t shift_left_63(std::uint64_t b) {
  return b << 63;
}
inline Bits shift_left_63(const Bits& b) {
  return b << Bits(63);
}
inline std::uint64_t shift_right_1(std::uint64_t b) {
  return b >> 1;
}
inline Bits shift_right_1(const Bits& b) {
  return b >> Bits(1);
}
inline std::uint64_t shift_right_52(std::uint64_t b) {
  return b >> 52;
}
inline Bits shift_right_52(const Bits& b) {
  return b >> Bits(52);
}

// Loads and stores of one V: kWidth consecutive lanes, or one lane on the scalar path.
template <class V>
V load(const double* p) {
  if constexpr (std::is_same_v<V, double>) {
    return *p;
  } else {
    return V::load_unaligned(p);
  }
}
inline void store(double* p, double v) {
  *p = v;
}
inline void store(double* p, const Batch& v) {
  v.store_unaligned(p);
}

// Lanes processed per step of a kernel over V.
template <class V>
inline constexpr std::size_t width_of = std::is_same_v<V, double> ? 1 : kWidth;

// The architecture xsimd compiled the vector path for ("avx512bw", "avx2", "sse2", ...).
inline const char* arch_name() {
  return xsimd::default_arch::name();
}

}  // namespace neuroevo::simd
