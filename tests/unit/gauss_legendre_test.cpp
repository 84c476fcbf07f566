#include "core/math/gauss_legendre.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ringtoss {
namespace {

// An N-point rule integrates x^k exactly on [−1, 1] for k ≤ 2N − 1: 2/(k+1) for even k, 0 for odd.
template <int N>
void ExpectExactForPolynomials() {
  const GaussLegendreRule<N> rule = MakeGaussLegendreRule<N>();
  for (int k = 0; k <= 2 * N - 1; ++k) {
    double sum = 0.0;
    for (int i = 0; i < N; ++i) sum += rule.w[i] * std::pow(rule.x[i], k);
    const double exact = (k % 2 == 0) ? 2.0 / (k + 1) : 0.0;
    EXPECT_NEAR(sum, exact, 1e-14) << "N = " << N << ", k = " << k;
  }
}

TEST(GaussLegendreTest, ExactForPolynomialsUpToDegreeTwoNMinusOne) {
  ExpectExactForPolynomials<2>();
  ExpectExactForPolynomials<5>();
  ExpectExactForPolynomials<12>();
}

TEST(GaussLegendreTest, TwoPointRuleIsPlusMinusOneOverRootThree) {
  const GaussLegendreRule<2> rule = MakeGaussLegendreRule<2>();
  EXPECT_NEAR(rule.x[0], 1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(rule.x[1], -1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(rule.w[0], 1.0, 1e-15);
  EXPECT_NEAR(rule.w[1], 1.0, 1e-15);
}

TEST(GaussLegendreTest, LargeRulesIntegrateASmoothFunction) {
  // ∫_{−1}^{1} e^x dx = e − 1/e.
  const GaussLegendreRule<64> rule = MakeGaussLegendreRule<64>();
  double sum = 0.0;
  for (int i = 0; i < 64; ++i) sum += rule.w[i] * std::exp(rule.x[i]);
  EXPECT_NEAR(sum, std::exp(1.0) - std::exp(-1.0), 1e-14);
}

}  // namespace
}  // namespace ringtoss
