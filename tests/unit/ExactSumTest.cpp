// The exact sum (core/ExactSum.hpp, theory.md §6.4): exact and correctly rounded against sums
// whose exact value is known, the same bits in any order and however the terms are split (into
// threads' partial sums, ranks), through a Kokkos reduction and the reduction over ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/Comm.hpp"
#include "core/ExactSum.hpp"
#include "core/Views.hpp"

namespace shrike {
namespace {

std::uint64_t bitsOf(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double sumOf(const std::vector<double>& v) {
  ExactSum s;
  for (double x : v) s += x;
  return s.value();
}

// Terms of every magnitude and sign, with heavy cancellation.
std::vector<double> wildTerms(int n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> e(-300, 300);
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    const double x = std::ldexp(u(g), e(g));
    v.push_back(x);
    if (i % 3 == 0) v.push_back(-x);  // exact cancellation
  }
  v.push_back(1e300), v.push_back(-1e300), v.push_back(5e-324), v.push_back(1.0);
  return v;
}

TEST(ExactSum, KnownExactValues) {
  EXPECT_EQ(sumOf({1e16, 1.0, -1e16}), 1.0);  // plain double addition gives 0
  // 0.1 + 0.2 - 0.3 exactly: the exact sum of the three doubles needs 55 bits, which long
  // double (64) holds, so one rounding to double gives the correctly rounded value.
  const long double ld = (long double)0.1 + (long double)0.2 - (long double)0.3;
  EXPECT_EQ(sumOf({0.1, 0.2, -0.3}), double(ld));
  EXPECT_EQ(sumOf({}), 0.0);
  EXPECT_EQ(sumOf({-0.0, 0.0}), 0.0);
  EXPECT_EQ(sumOf({5e-324, 5e-324, 5e-324}), 3 * 5e-324);  // subnormals
  EXPECT_EQ(sumOf({std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 2.0}),
            2.0);
  EXPECT_EQ(sumOf({-3.5, 1.25}), -2.25);
  EXPECT_EQ(sumOf({std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}),
            std::numeric_limits<double>::infinity());  // overflow of the result only
  // Integers: exact sums of 1..n.
  std::vector<double> ints;
  for (int i = 1; i <= 100000; ++i) ints.push_back(double(i)), ints.push_back(-0.5 * i);
  EXPECT_EQ(sumOf(ints), 0.5 * 100000.0 * 100001.0 / 2);
}

TEST(ExactSum, RoundsToNearestEven) {
  const double big = 9007199254740992.0;            // 2^53
  EXPECT_EQ(sumOf({big, 1.0}), big);                // a tie: to even (2^53)
  EXPECT_EQ(sumOf({big, 1.0, 1.0}), big + 2);       // exactly representable
  EXPECT_EQ(sumOf({big, 1.0, 0x1p-100}), big + 2);  // just above the tie: up
  EXPECT_EQ(sumOf({big, 3.0}), big + 4);            // a tie between 2^53+2 and +4: to even
  EXPECT_EQ(sumOf({-big, -1.0, -0x1p-100}), -(big + 2));
  EXPECT_EQ(sumOf({1.0, 0x1p-53}), 1.0);  // tie below 1 + 2^-52: to even
  EXPECT_EQ(sumOf({1.0, 0x1p-53, 0x1p-1074}), 1.0 + 0x1p-52);
}

TEST(ExactSum, NonFiniteTerms) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(sumOf({1.0, std::nan("")})));
  EXPECT_TRUE(std::isnan(sumOf({inf, -inf})));
  EXPECT_EQ(sumOf({inf, 1.0, inf}), inf);
  EXPECT_EQ(sumOf({-inf, 1e300}), -inf);
}

TEST(ExactSum, SameBitsInAnyOrderAndSplit) {
  std::vector<double> v = wildTerms(20000, 7);
  const double ref = sumOf(v);
  std::mt19937 g(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(v.begin(), v.end(), g);
    EXPECT_EQ(bitsOf(sumOf(v)), bitsOf(ref));
    // Split into partial accumulators joined in another order.
    std::vector<ExactSum> parts(size_t(3 + trial));
    for (size_t i = 0; i < v.size(); ++i) parts[i % parts.size()] += v[i];
    ExactSum joined;
    for (size_t k = parts.size(); k-- > 0;) joined += parts[k];
    EXPECT_EQ(bitsOf(joined.value()), bitsOf(ref));
  }
  // The plain double sum of these terms depends on the order (the test would be empty
  // otherwise).
  double a = 0, b = 0;
  for (double x : v) a += x;
  for (size_t i = v.size(); i-- > 0;) b += v[i];
  EXPECT_NE(bitsOf(a), bitsOf(b));
}

TEST(ExactSum, ManyTermsNormalise) {
  // More additions than between two normalisations (2^29): 2^29 + 12345 terms of a full
  // 53-bit mantissa, against the exact product in 128-bit integers (rounded once).
  if (Comm::world().size() > 1) GTEST_SKIP() << "the same on every rank: run at 1 rank only";
  ExactSum s;
  const double x = std::ldexp(double((1LL << 53) - 1), -20);
  const long long n = (1LL << 29) + 12345;
  for (long long i = 0; i < n; ++i) s += x;
  const __int128 exact = (__int128)n * ((1LL << 53) - 1);
  EXPECT_EQ(bitsOf(s.value()), bitsOf(std::ldexp(double(exact), -20)));
}

TEST(ExactSum, KokkosReductionAndRanks) {
  // Every rank takes a different share of the same global terms: the total over ranks has the
  // same bits as the sum of all terms on one process.
  const Comm& comm = Comm::world();
  const std::vector<double> all = wildTerms(30000, 11);
  const double ref = sumOf(all);
  const int r = comm.rank(), nr = comm.size();
  // Uneven, interleaved shares.
  std::vector<double> mine;
  for (size_t i = 0; i < all.size(); ++i)
    if (int((i * 7 + i / 13) % size_t(nr)) == r) mine.push_back(all[i]);
  ScalarView d("terms", mine.size());
  auto h = Kokkos::create_mirror_view(d);
  for (size_t i = 0; i < mine.size(); ++i) h(i) = mine[i];
  Kokkos::deep_copy(d, h);
  ExactSums<2> local;
  Kokkos::parallel_reduce(
      "test::exact_sum", RangePolicy(0, int(mine.size())),
      KOKKOS_LAMBDA(int i, ExactSums<2>& q) {
        q[0] += d(i);
        q[1] += 2 * d(i);
      },
      ExactReducer<ExactSums<2>>(local));
  std::vector<ExactSum> v = {local[0], local[1]};
  comm.sumAll(v);
  EXPECT_EQ(bitsOf(v[0].value()), bitsOf(ref));
  EXPECT_EQ(bitsOf(v[1].value()), bitsOf(2 * ref));  // doubling is exact
  // Saved as words and summed over ranks (a checkpoint read on another number of ranks).
  std::vector<double> w = local[0].words();
  comm.sumAll(w);
  EXPECT_EQ(bitsOf(ExactSum::fromWords(w).value()), bitsOf(ref));
}

}  // namespace
}  // namespace shrike
