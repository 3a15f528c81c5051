#pragma once
// Lane-generic arithmetic for the lockstep kernels (docs/design.md §8, docs/performance.md).
//
// A kernel is written once as a template over its value type V and instantiated twice: V = double is the scalar
// reference, V = simd::Batch (xsimd, as many doubles as the target's widest vector register) is the vectorised path
// (a kernel may also run a few lanes in a narrower register, Batch2 or Batch4: the primitives below take any).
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
// Registers of 2 and 4 doubles (SSE2's, AVX2's) where the widest one is wider, for a kernel that runs a chunk of a
// few lanes: a decision across a register costs about the same whatever few lanes it carries, and less in a narrower
// register (docs/performance.md). Batch itself where the target has nothing narrower of that width.
#if XSIMD_WITH_AVX
using Batch2 = xsimd::batch<double, xsimd::sse2>;
#else
using Batch2 = Batch;
#endif
#if XSIMD_WITH_AVX512F && XSIMD_WITH_AVX2
using Batch4 = xsimd::batch<double, xsimd::avx2>;
#else
using Batch4 = Batch;
#endif

template <class V>
struct Lane;
template <>
struct Lane<double> {
  using mask = bool;
  using bits = std::uint64_t;
};
// Any xsimd register of doubles: the widest (Batch) and the narrower ones a kernel may pick for a few lanes
// (xsimd::batch<double, xsimd::avx2>, …). Every primitive below is written once for all of them.
template <class A>
struct Lane<xsimd::batch<double, A>> {
  using mask = xsimd::batch_bool<double, A>;
  using bits = xsimd::batch<std::uint64_t, A>;
};
template <class A>
using BatchOf = xsimd::batch<double, A>;
template <class A>
using MaskIn = xsimd::batch_bool<double, A>;
template <class A>
using BitsIn = xsimd::batch<std::uint64_t, A>;
template <class V>
using MaskOf = typename Lane<V>::mask;
template <class V>
using BitsOf = typename Lane<V>::bits;

// Selection and mask logic.
inline double select(bool m, double a, double b) {
  return m ? a : b;
}
template <class A>
BatchOf<A> select(const MaskIn<A>& m, const BatchOf<A>& a, const BatchOf<A>& b) {
  return xsimd::select(m, a, b);
}
inline bool both(bool a, bool b) {
  return a && b;
}
template <class A>
MaskIn<A> both(const MaskIn<A>& a, const MaskIn<A>& b) {
  return a & b;
}
inline bool either(bool a, bool b) {
  return a || b;
}
template <class A>
MaskIn<A> either(const MaskIn<A>& a, const MaskIn<A>& b) {
  return a | b;
}
inline bool negate(bool a) {
  return !a;
}
template <class A>
MaskIn<A> negate(const MaskIn<A>& a) {
  return ~a;
}
inline bool any(bool a) {
  return a;
}
template <class A>
bool any(const MaskIn<A>& a) {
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
template <class A>
BitsIn<A> to_bits(const BatchOf<A>& x) {
  return xsimd::bitwise_cast<BitsIn<A>>(x);
}
inline double from_bits(std::uint64_t b) {
  return std::bit_cast<double>(b);
}
template <class A>
BatchOf<A> from_bits(const BitsIn<A>& b) {
  return xsimd::bitwise_cast<BatchOf<A>>(b);
}

// −x by flipping the sign bit (xsimd 8.1's AVX-512 negation computes 0 − x, which turns −0 into +0).
inline double neg(double x) {
  return -x;
}
template <class A>
BatchOf<A> neg(const BatchOf<A>& x) {
  return from_bits(to_bits(x) ^ BitsIn<A>(1ULL << 63));
}

// The magnitude of a with the sign of x (IEEE copysign), exact.
inline double copy_sign(double a, double x) {
  return std::copysign(a, x);
}
template <class A>
BatchOf<A> copy_sign(const BatchOf<A>& a, const BatchOf<A>& x) {
  const BitsIn<A> sign(1ULL << 63);
  return from_bits((to_bits(a) & ~sign) | (to_bits(x) & sign));
}

// |x|, exact.
inline double abs(double x) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & ~(1ULL << 63));
}
template <class A>
BatchOf<A> abs(const BatchOf<A>& x) {
  return xsimd::abs(x);
}
// min/max with one NaN rule for both paths: min(a, b) = b < a ? b : a.
// Square root, correctly rounded (IEEE 754), so the same bits on both paths. The vector path takes each lane's
// std::sqrt (GCC 12 warns falsely inside its own _mm512_sqrt_pd under -Werror).
inline double sqrt(double x) {
  return std::sqrt(x);
}
template <class A>
BatchOf<A> sqrt(const BatchOf<A>& x) {
  alignas(A::alignment()) double v[BatchOf<A>::size];
  x.store_aligned(v);
  for (double& e : v) e = std::sqrt(e);
  return BatchOf<A>::load_aligned(v);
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

// Shifts of bit patterns by 52 (the width of a double's mantissa field), and the few others the kernels need. An
// AVX-512 register shifts by a vector of counts: GCC 12's immediate-count AVX-512 shift intrinsics trip -Wuninitialized
// inside its own headers (GCC PR 105593); narrower ones by an immediate count.
namespace detail {
template <int N, bool Left, class A>
BitsIn<A> shifted(const BitsIn<A>& b) {
  if constexpr (BitsIn<A>::size == 8) {
    return Left ? b << BitsIn<A>(N) : b >> BitsIn<A>(N);
  } else {
    return Left ? b << N : b >> N;
  }
}
}  // namespace detail
inline std::uint64_t shift_left_2(std::uint64_t b) {
  return b << 2;
}
template <class A>
BitsIn<A> shift_left_2(const BitsIn<A>& b) {
  return detail::shifted<2, true>(b);
}
inline std::uint64_t shift_left_52(std::uint64_t b) {
  return b << 52;
}
template <class A>
BitsIn<A> shift_left_52(const BitsIn<A>& b) {
  return detail::shifted<52, true>(b);
}
inline std::uint64_t shift_left_62(std::uint64_t b) {
  return b << 62;
}
template <class A>
BitsIn<A> shift_left_62(const BitsIn<A>& b) {
  return detail::shifted<62, true>(b);
}
inline std::uint64_t shift_left_63(std::uint64_t b) {
  return b << 63;
}
template <class A>
BitsIn<A> shift_left_63(const BitsIn<A>& b) {
  return detail::shifted<63, true>(b);
}
inline std::uint64_t shift_right_1(std::uint64_t b) {
  return b >> 1;
}
template <class A>
BitsIn<A> shift_right_1(const BitsIn<A>& b) {
  return detail::shifted<1, false>(b);
}
inline std::uint64_t shift_right_52(std::uint64_t b) {
  return b >> 52;
}
template <class A>
BitsIn<A> shift_right_52(const BitsIn<A>& b) {
  return detail::shifted<52, false>(b);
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
template <class A>
void store(double* p, const BatchOf<A>& v) {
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
