#pragma once
// Gauss–Legendre nodes and weights on [-1, 1], computed once per order (Newton on P_n).
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace icebond::hydro {

struct GaussLegendre {
  std::vector<double> nodes, weights;
  explicit GaussLegendre(int n) : nodes(n), weights(n) {
    if (n < 1) throw std::invalid_argument("GaussLegendre: order must be >= 1");
    for (int i = 0; i < n; ++i) {
      double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
      double dp = 0.0;
      for (int iter = 0; iter < 100; ++iter) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-15) break;
      }
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      nodes[i] = x;
      weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
  }
};

// Cached rule of order n (n <= 32).
inline const GaussLegendre& gaussLegendre(int n) {
  static const std::vector<GaussLegendre> rules = [] {
    std::vector<GaussLegendre> r;
    for (int k = 1; k <= 32; ++k) r.emplace_back(k);
    return r;
  }();
  if (n < 1 || n > 32) throw std::invalid_argument("gaussLegendre: order must be in [1, 32]");
  return rules[n - 1];
}

}  // namespace icebond::hydro
