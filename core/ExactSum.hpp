// An exact sum of doubles (a fixed-point "superaccumulator", theory.md §6.4): every term is
// added without rounding into integer chunks that span the whole double range, so the result —
// rounded once, at the end — does not depend on the order of the terms, on how they are split
// among threads or ranks, or on how partial sums are joined. The global sums of the time
// history (energies, momentum, mass), the rigid bodies' resultants and every other reduction
// whose value must be the same bits on any number of ranks go through it.
//
// Representation: a double is M 2^e with M < 2^53 and e >= -1074; chunk j holds digits of
// weight 2^(32 j + kLowExponent) in a signed 64-bit integer, so a chunk takes 2^31 additions of
// a 32-bit digit before it can overflow: `add` counts the terms and carries (normalises) long
// before. Non-finite terms are counted apart (+inf, -inf, NaN), so the sum of a NaN is NaN and
// +inf + -inf is NaN, as in floating point.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include <Kokkos_Core.hpp>

namespace shrike {

struct ExactSum {
  static constexpr int kChunks = 67;          // 32 bits each: 2^-1088 ... 2^1056
  static constexpr int kLowExponent = -1088;  // weight of chunk 0's lowest bit
  static constexpr std::int64_t kNormaliseEvery = std::int64_t(1) << 29;
  // The words of a reduction over ranks: the chunks, then +inf, -inf and NaN counts.
  static constexpr int kWords = kChunks + 3;

  std::int64_t w[kWords];
  std::int64_t terms;  // additions since the last normalisation

  KOKKOS_INLINE_FUNCTION ExactSum() : terms(0) {
    for (int j = 0; j < kWords; ++j) w[j] = 0;
  }
  KOKKOS_INLINE_FUNCTION explicit ExactSum(double x) : ExactSum() { add(x); }

  KOKKOS_INLINE_FUNCTION void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int biased = int((bits >> 52) & 0x7ff);
    std::uint64_t m = bits & ((std::uint64_t(1) << 52) - 1);
    const bool negative = (bits >> 63) != 0;
    if (biased == 0x7ff) {
      ++w[m != 0 ? kChunks + 2 : (negative ? kChunks + 1 : kChunks)];
      return;
    }
    if (biased == 0 && m == 0) return;  // +0 and -0 add nothing
    if (biased != 0) m |= std::uint64_t(1) << 52;
    // x = m 2^(max(biased, 1) - 1075); bit 0 of m sits at position p above 2^kLowExponent.
    const int p = (biased == 0 ? 1 : biased) - 1075 - kLowExponent;
    const int j = p >> 5, s = p & 31;
    // m 2^s < 2^85: three 32-bit digits.
    const std::uint64_t lo = (m << s) & 0xffffffffu;
    const std::uint64_t mid = s == 0 ? (m >> 32) : ((m >> (32 - s)) & 0xffffffffu);
    const std::uint64_t hi = s == 0 ? 0 : (m >> (64 - s));
    if (negative) {
      w[j] -= std::int64_t(lo), w[j + 1] -= std::int64_t(mid), w[j + 2] -= std::int64_t(hi);
    } else {
      w[j] += std::int64_t(lo), w[j + 1] += std::int64_t(mid), w[j + 2] += std::int64_t(hi);
    }
    if (++terms >= kNormaliseEvery) normalise();
  }

  KOKKOS_INLINE_FUNCTION ExactSum& operator+=(double x) {
    add(x);
    return *this;
  }
  KOKKOS_INLINE_FUNCTION ExactSum& operator+=(const ExactSum& o) {
    if (terms + o.terms >= kNormaliseEvery) normalise();
    for (int j = 0; j < kWords; ++j) w[j] += o.w[j];
    terms += o.terms > 0 ? o.terms : 1;
    if (terms >= kNormaliseEvery) normalise();
    return *this;
  }

  // Carries so that chunks 0 .. kChunks-2 lie in [0, 2^32); the top chunk keeps the sign. The
  // value is unchanged.
  KOKKOS_INLINE_FUNCTION void normalise() {
    for (int j = 0; j + 1 < kChunks; ++j) {
      const std::int64_t carry = w[j] >> 32;  // arithmetic shift: floor(w / 2^32)
      w[j] -= carry * (std::int64_t(1) << 32);
      w[j + 1] += carry;
    }
    terms = 0;
  }

  // The words as doubles (exact: normalised chunks are below 2^32), for checkpoints; a sum of
  // such word lists (another number of ranks reading them) is again a valid ExactSum.
  std::vector<double> words() const {
    ExactSum a = *this;
    a.normalise();
    return std::vector<double>(a.w, a.w + kWords);
  }
  static ExactSum fromWords(const std::vector<double>& v) {
    ExactSum a;
    for (int j = 0; j < kWords && j < int(v.size()); ++j) a.w[j] = std::int64_t(v[size_t(j)]);
    a.terms = 1 << 20;  // summed lists: leave room as for many terms
    return a;
  }

  // The sum rounded to the nearest double (ties to even).
  KOKKOS_INLINE_FUNCTION double value() const {
    if (w[kChunks + 2] > 0 || (w[kChunks] > 0 && w[kChunks + 1] > 0)) return nan();
    if (w[kChunks] > 0) return inf(false);
    if (w[kChunks + 1] > 0) return inf(true);
    ExactSum a = *this;
    a.normalise();
    const bool negative = a.w[kChunks - 1] < 0;
    std::uint64_t u[kChunks];  // |sum| as an unsigned big integer, 32 bits per word
    if (negative) {
      // Two's complement negation of the chunk sequence.
      std::uint64_t carry = 1;
      for (int j = 0; j < kChunks; ++j) {
        const std::uint64_t d = (~std::uint64_t(a.w[j]) & 0xffffffffu) + carry;
        u[j] = d & 0xffffffffu, carry = d >> 32;
      }
    } else {
      for (int j = 0; j < kChunks; ++j) u[j] = std::uint64_t(a.w[j]) & 0xffffffffu;
    }
    int top = kChunks - 1;
    while (top >= 0 && u[top] == 0) --top;
    if (top < 0) return 0.0;
    // The leading 64 bits, with every bit below them folded into the lowest (sticky) bit:
    // the conversion of a 64-bit integer to double then rounds as the exact value would.
    int lead = 31;
    while (((u[top] >> lead) & 1u) == 0) --lead;
    const int msb = 32 * top + lead;  // position of the leading bit
    const int shift = msb - 63;       // bit position of the 64-bit window's lowest bit
    std::uint64_t window = 0;
    bool sticky = false;
    for (int j = 0; j <= top; ++j) {
      const int at = 32 * j - shift;  // where chunk j's bit 0 lands in the window
      if (at >= 64 || u[j] == 0) continue;
      if (at >= 0) {
        window |= u[j] << at;
      } else if (at > -32) {
        window |= u[j] >> (-at);
        sticky = sticky || (u[j] & ((std::uint64_t(1) << (-at)) - 1)) != 0;
      } else {
        sticky = true;
      }
    }
    if (sticky) window |= 1;
    const double r = scale(double(window), shift + kLowExponent);
    return negative ? -r : r;
  }

 private:
  KOKKOS_INLINE_FUNCTION static double nan() { return __builtin_nan(""); }
  KOKKOS_INLINE_FUNCTION static double inf(bool negative) {
    return negative ? -__builtin_huge_val() : __builtin_huge_val();
  }
  // 2^k for -1022 <= k <= 1023, from its bits.
  KOKKOS_INLINE_FUNCTION static double pow2(int k) {
    const std::uint64_t bits = std::uint64_t(k + 1023) << 52;
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  // x 2^e by exact powers of two: x >= 1 stays normal after the first factor (>= 2^-1000), so
  // the only rounding is the last factor's, where the result is subnormal.
  KOKKOS_INLINE_FUNCTION static double scale(double x, int e) {
    while (e != 0) {
      const int k = e > 1000 ? 1000 : (e < -1000 ? -1000 : e);
      x *= pow2(k);
      e -= k;
    }
    return x;
  }
};

// N exact sums reduced together in one pass (energies, momentum components, ...).
template <int N>
struct ExactSums {
  ExactSum s[N];
  KOKKOS_INLINE_FUNCTION ExactSum& operator[](int k) { return s[k]; }
  KOKKOS_INLINE_FUNCTION const ExactSum& operator[](int k) const { return s[k]; }
  KOKKOS_INLINE_FUNCTION ExactSums& operator+=(const ExactSums& o) {
    for (int k = 0; k < N; ++k) s[k] += o.s[k];
    return *this;
  }
};

// Kokkos reducer for ExactSum or ExactSums<N>:
// parallel_reduce(label, policy, f(i, T&), ExactReducer<T>(result)).
template <class T>
struct ExactReducer {
  using reducer = ExactReducer;
  using value_type = T;
  using result_view_type = Kokkos::View<T, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>;
  T* target;
  KOKKOS_INLINE_FUNCTION explicit ExactReducer(T& s) : target(&s) {}
  KOKKOS_INLINE_FUNCTION void join(value_type& dst, const value_type& src) const { dst += src; }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& dst, const volatile value_type& src) const {
    T a = const_cast<const T&>(dst), b = const_cast<const T&>(src);
    a += b;
    const_cast<T&>(dst) = a;
  }
  KOKKOS_INLINE_FUNCTION void init(value_type& v) const { v = T(); }
  KOKKOS_INLINE_FUNCTION value_type& reference() const { return *target; }
  result_view_type view() const { return result_view_type(target); }
  KOKKOS_INLINE_FUNCTION bool references_scalar() const { return true; }
};

}  // namespace shrike
