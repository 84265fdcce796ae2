#include "hydro/hull_profile.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hydro/quadrature.h"
#include "common/validation.h"

namespace icebond::hydro {

HullProfile::HullProfile(std::vector<ProfileStation> stations) : m_stations(std::move(stations)) {
  if (m_stations.size() < 2)
    throw ParameterError("hull profile: needs at least 2 (z, r) stations, got " +
                         std::to_string(m_stations.size()));
  for (std::size_t i = 0; i < m_stations.size(); ++i) {
    requirePositive("hull profile station " + std::to_string(i) + " radius", m_stations[i].radius);
    if (!std::isfinite(m_stations[i].z))
      throw ParameterError("hull profile station " + std::to_string(i) + " z is not finite");
    if (i > 0 && !(m_stations[i].z > m_stations[i - 1].z))
      throw ParameterError("hull profile: station z must increase strictly (station " + std::to_string(i) +
                           " z = " + std::to_string(m_stations[i].z) +
                           " <= " + std::to_string(m_stations[i - 1].z) + ")");
  }
}

double HullProfile::radiusAt(double z) const {
  if (m_stations.empty() || z < bottom() || z > top()) return 0.0;
  for (std::size_t i = 1; i < m_stations.size(); ++i) {
    const auto& a = m_stations[i - 1];
    const auto& b = m_stations[i];
    if (z <= b.z) return a.radius + (b.radius - a.radius) * (z - a.z) / (b.z - a.z);
  }
  return m_stations.back().radius;
}

double HullProfile::maxRadius() const {
  double r = 0.0;
  for (const auto& s : m_stations) r = std::max(r, s.radius);
  return r;
}

double HullProfile::areaMoment(int k, double zw) const {
  // pi r^2 z^k is a polynomial of degree <= 4 on each segment: 3-point Gauss is exact
  const GaussLegendre& gl = gaussLegendre(3);
  double sum = 0.0;
  for (std::size_t i = 1; i < m_stations.size(); ++i) {
    const double z0 = m_stations[i - 1].z;
    const double z1 = std::min(m_stations[i].z, zw);
    if (z1 <= z0) break;
    const double mid = 0.5 * (z0 + z1), half = 0.5 * (z1 - z0);
    for (int q = 0; q < 3; ++q) {
      const double z = mid + half * gl.nodes[q];
      const double r = radiusAt(z);
      sum += gl.weights[q] * half * M_PI * r * r * std::pow(z, k);
    }
  }
  return sum;
}

UprightDisplacement HullProfile::uprightBelow(double zw) const {
  UprightDisplacement d;
  d.volume = areaMoment(0, zw);
  d.centroidZ = d.volume > 0 ? areaMoment(1, zw) / d.volume : 0.0;
  d.waterlineRadius = radiusAt(zw);
  d.waterplaneArea = M_PI * d.waterlineRadius * d.waterlineRadius;
  d.waterplaneInertia = 0.25 * M_PI * std::pow(d.waterlineRadius, 4);
  return d;
}

SubmergedVolume HullProfile::submerged(const Eigen::Isometry3d& pose, int gaussPoints) const {
  const GaussLegendre& gl = gaussLegendre(std::clamp(gaussPoints, 2, 32));
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Vector3d axis = pose.linear().col(2);
  const double sinTilt = std::hypot(axis.x(), axis.y());
  const bool tilted = sinTilt > 1e-12;
  // direction in the disc plane along which world z rises fastest
  const Eigen::Vector3d up = tilted ? Eigen::Vector3d((Eigen::Vector3d::UnitZ() - axis.z() * axis) / sinTilt)
                                    : Eigen::Vector3d::Zero();
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  // one disc at axial station s: submerged area and first moment
  auto disc = [&](double s, double r, double weight) {
    const double h = t.z() + axis.z() * s;  // world height of the disc centre
    const Eigen::Vector3d centre = t + axis * s;
    double area, etaMoment = 0.0;
    if (!tilted) {
      area = h < 0 ? M_PI * r * r : 0.0;
    } else {
      const double u = -h / (sinTilt * r);  // water line position across the disc, -1 (dry) .. 1 (wet)
      if (u >= 1.0) {
        area = M_PI * r * r;
      } else if (u <= -1.0) {
        return;
      } else {
        const double alpha = std::acos(u), sa = std::sin(alpha);
        area = r * r * (M_PI - alpha + sa * u);
        etaMoment = -2.0 / 3.0 * r * r * r * sa * sa * sa;
      }
    }
    volume += weight * area;
    moment += weight * (area * centre + etaMoment * up);
  };
  for (std::size_t i = 1; i < m_stations.size(); ++i) {
    const double s0 = m_stations[i - 1].z, s1 = m_stations[i].z;
    const double r0 = m_stations[i - 1].radius;
    const double slope = (m_stations[i].radius - r0) / (s1 - s0);
    // kinks: where the disc starts and stops cutting the water plane, h(s) = +-r(s) sin(tilt)
    double breaks[4];
    int nb = 0;
    breaks[nb++] = s0;
    for (double sign : {1.0, -1.0}) {
      const double coef = axis.z() - sign * sinTilt * slope;
      if (std::abs(coef) < 1e-300) continue;
      const double s = (-t.z() + sign * sinTilt * (r0 - slope * s0)) / coef;
      if (s > s0 && s < s1) breaks[nb++] = s;
      if (!tilted) break;
    }
    breaks[nb++] = s1;
    for (int a = 1; a < nb; ++a)  // insertion sort of <= 4 values
      for (int b = a; b > 0 && breaks[b] < breaks[b - 1]; --b) std::swap(breaks[b], breaks[b - 1]);
    for (int b = 1; b < nb; ++b) {
      const double a = breaks[b - 1], c = breaks[b];
      if (c <= a) continue;
      const double mid = 0.5 * (a + c), half = 0.5 * (c - a);
      const double hMid = t.z() + axis.z() * mid;
      const double rMid = r0 + slope * (mid - s0);
      const bool partial = tilted && std::abs(hMid) < sinTilt * rMid;
      for (std::size_t q = 0; q < gl.nodes.size(); ++q) {
        const double x = gl.nodes[q];
        double s, w;
        if (partial) {
          // s = mid + half sin(pi x / 2): smooths the (1-u)^(3/2) end behaviour of the segment area
          s = mid + half * std::sin(0.5 * M_PI * x);
          w = gl.weights[q] * half * 0.5 * M_PI * std::cos(0.5 * M_PI * x);
        } else {
          s = mid + half * x;
          w = gl.weights[q] * half;
        }
        disc(s, r0 + slope * (s - s0), w);
      }
    }
  }
  SubmergedVolume out;
  out.volume = volume;
  out.centroid = volume > 0 ? Eigen::Vector3d(moment / volume) : t;
  return out;
}

std::vector<HullStrip> HullProfile::strips(double maxLength, double zTop) const {
  requirePositive("strip length", maxLength);
  std::vector<HullStrip> out;
  for (std::size_t i = 1; i < m_stations.size(); ++i) {
    const double z0 = m_stations[i - 1].z, z1 = std::min(m_stations[i].z, zTop);
    if (z1 <= z0) break;
    const int n = std::max(1, int(std::ceil((z1 - z0) / maxLength - 1e-9)));
    for (int k = 0; k < n; ++k) {
      HullStrip s;
      s.zLow = z0 + (z1 - z0) * k / n;
      s.zHigh = z0 + (z1 - z0) * (k + 1) / n;
      s.diameter = 2.0 * radiusAt(0.5 * (s.zLow + s.zHigh));
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace icebond::hydro
