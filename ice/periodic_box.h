#pragma once
// Periodic boundaries in x and/or y (wide ice sheets, granular beds).
#include <Eigen/Core>
#include <cmath>

namespace icebond::ice {

struct PeriodicBox {
  bool periodicX = false;
  bool periodicY = false;
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();  // [m] box corner (x, y)
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();  // [m]

  bool any() const { return periodicX || periodicY; }
  double lengthX() const { return upper.x() - lower.x(); }
  double lengthY() const { return upper.y() - lower.y(); }

  // Shortest periodic image of a separation vector between two wrapped positions (|d| < 1.5 L:
  // one conditional shift suffices, no division in the pair loop).
  Eigen::Vector3d minimumImage(Eigen::Vector3d d) const {
    if (periodicX) minimumImageAxis(d.x(), lengthX(), 0.5 * lengthX());
    if (periodicY) minimumImageAxis(d.y(), lengthY(), 0.5 * lengthY());
    return d;
  }
  // One axis of it, for pair loops that keep the components in registers (half = 0.5 * length).
  static void minimumImageAxis(double& d, double length, double half) {
    if (d > half) d -= length;
    else if (d < -half) d += length;
  }
  // The same shift over lanes [0, count) of one component, as selects the compiler vectorises (the
  // same values as minimumImageAxis lane by lane).
  static void minimumImageLanes(double* d, int count, double length, double half) {
#pragma omp simd
    for (int l = 0; l < count; ++l) {
      const double v = d[l];
      d[l] = v > half ? v - length : (v < -half ? v + length : v);
    }
  }

  // Brings a position back into [lower, upper) along the periodic axes.
  void wrap(Eigen::Vector3d& p) const {
    if (periodicX) wrapCoordinate(p.x(), lower.x(), upper.x());
    if (periodicY) wrapCoordinate(p.y(), lower.y(), upper.y());
  }
  // Integration calls this every step for every particle: inside, or one period out (the usual
  // cases), it needs no division.
  static void wrapCoordinate(double& c, double lo, double hi) {
    if (c >= lo && c < hi) return;
    const double l = hi - lo;
    if (c >= hi && c < hi + l) c -= l;
    else if (c < lo && c >= lo - l) c += l;
    else c -= l * std::floor((c - lo) / l);
    if (c >= hi || c < lo) c = lo;  // rounding put it on the upper edge: it was within an ulp of lo
  }

  void validate() const;
};

}  // namespace icebond::ice
