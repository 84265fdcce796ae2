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
    if (periodicX) {
      const double l = lengthX();
      if (d.x() > 0.5 * l) d.x() -= l;
      else if (d.x() < -0.5 * l) d.x() += l;
    }
    if (periodicY) {
      const double l = lengthY();
      if (d.y() > 0.5 * l) d.y() -= l;
      else if (d.y() < -0.5 * l) d.y() += l;
    }
    return d;
  }

  // Brings a position back into [lower, upper) along the periodic axes.
  void wrap(Eigen::Vector3d& p) const {
    if (periodicX) p.x() -= lengthX() * std::floor((p.x() - lower.x()) / lengthX());
    if (periodicY) p.y() -= lengthY() * std::floor((p.y() - lower.y()) / lengthY());
  }

  void validate() const;
};

}  // namespace icebond::ice
