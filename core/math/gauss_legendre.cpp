#include "core/math/gauss_legendre.h"

#include <cmath>

namespace ringtoss {

void FillGaussLegendre(int n, double* x_out, double* w_out) {
  constexpr double pi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      // P_n(x) by the three-term recurrence; P_n'(x) from P_n and P_{n−1}.
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    x_out[i] = x;
    w_out[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
}

}  // namespace ringtoss
