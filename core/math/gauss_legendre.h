// Gauss–Legendre quadrature on [−1, 1]: N nodes and weights, exact for polynomials of degree up to
// 2N − 1. Used where a smooth integrand is integrated many times (the ring's section moments, the
// air model's ellipsoid integrals), so each user builds its rule once.
#pragma once

#include <array>

namespace ringtoss {

template <int N>
struct GaussLegendreRule {
  std::array<double, N> x{};  // nodes, descending from near 1 to near −1
  std::array<double, N> w{};  // weights, summing to 2
};

// Fills n nodes and weights (Newton on P_n from Tricomi's first guess, to 1e-16).
void FillGaussLegendre(int n, double* x, double* w);

template <int N>
GaussLegendreRule<N> MakeGaussLegendreRule() {
  GaussLegendreRule<N> rule;
  FillGaussLegendre(N, rule.x.data(), rule.w.data());
  return rule;
}

}  // namespace ringtoss
