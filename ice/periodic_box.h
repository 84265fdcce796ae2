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

  // Shortest periodic image of a separation vector.
  Eigen::Vector3d minimumImage(Eigen::Vector3d d) const {
    if (periodicX) d.x() -= lengthX() * std::nearbyint(d.x() / lengthX());
    if (periodicY) d.y() -= lengthY() * std::nearbyint(d.y() / lengthY());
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
