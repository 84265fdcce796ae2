#include "ice/material.h"

#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "common/validation.h"

namespace icebond::ice {

void Material::validate() const {
  requireRange("material '" + name + "' youngs-modulus", youngsModulus, 0.0, false, 1e15, true);
  requireRange("material '" + name + "' poisson-ratio", poissonRatio, -1.0, false, 0.5, false);
  requireRange("material '" + name + "' density", density, 0.0, false, 1e6, true);
  requireRange("material '" + name + "' restitution", restitution, kMinRestitution, true, 1.0, true);
  requireRange("material '" + name + "' friction", friction, 0.0, true, 1e3, true);
}

Material defaultIce() { return Material{}; }

Material defaultSteel() {
  Material m;
  m.name = "steel";
  m.youngsModulus = 210e9;
  m.poissonRatio = 0.3;
  m.density = 7850.0;
  m.restitution = 0.1;
  m.friction = 0.3;
  return m;
}

double hertzRestitutionFromDampingRatio(double beta) {
  // Non-dimensional normal impact: x'' = -(4/3) x^{3/2} - 2 sqrt(5/6) (-beta) sqrt(2) x^{1/4} x',
  // i.e. Y* sqrt(R*) = m* = v0 = 1 scaled away (the rebound ratio depends on beta only).
  // The total force is clamped at zero (no attraction), as in the contact law itself.
  const double c = 2.0 * std::sqrt(5.0 / 6.0) * (-beta) * std::sqrt(2.0);
  auto accel = [c](double x, double v) {
    if (x <= 0.0) return 0.0;
    const double f = (4.0 / 3.0) * x * std::sqrt(x) + c * std::sqrt(std::sqrt(x)) * v;
    return f > 0.0 ? -f : 0.0;
  };
  // RK4 on (x, v); the contact lasts ~3.2 time units at v0 = 1 for beta = 0.
  const double h = 2e-4;
  double x = 0.0, v = 1.0;
  for (int n = 0; n < 10'000'000; ++n) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0.0 && n > 0) {
      // once the force has vanished the velocity is constant: the exit speed is vn
      return -vn;
    }
    x = xn;
    v = vn;
  }
  throw std::runtime_error("hertzRestitutionFromDampingRatio: contact did not end");
}

double dampingRatioFromRestitution(double e, RestitutionModel model) {
  requireRange("restitution", e, 0.0, false, 1.0, true);
  if (e >= 1.0) return 0.0;
  const double closed = std::log(e) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI);
  if (model != RestitutionModel::ExactHertz) return closed;
  // the bisection integrates ~60 contact ODEs: remember results (set-up only, several material pairs)
  static std::mutex cacheMutex;
  static std::map<double, double> cache;
  {
    std::lock_guard<std::mutex> lock(cacheMutex);
    if (auto it = cache.find(e); it != cache.end()) return it->second;
  }
  // The Hertz rebound ratio falls monotonically with -beta: bisect on beta in (-1, 0).
  double lo = -1.0, hi = 0.0;  // e(lo) < e < e(hi) = 1
  while (hertzRestitutionFromDampingRatio(lo) > e) lo *= 2.0;
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertzRestitutionFromDampingRatio(mid) > e ? hi : lo) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  std::lock_guard<std::mutex> lock(cacheMutex);
  cache[e] = beta;
  return beta;
}

}  // namespace icebond::ice
