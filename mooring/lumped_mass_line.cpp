#include "mooring/lumped_mass_line.h"

#include <complex>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/validation.h"
#include "mooring/catenary.h"

namespace icebond::mooring {

LumpedMassLine::LumpedMassLine(const LineProperties& properties, const MooringEnvironment& environment,
                               double unstretchedLength, int segmentCount)
    : m_properties(properties), m_environment(environment), m_unstretchedLength(unstretchedLength),
      m_segmentCount(segmentCount) {
  properties.validate();
  environment.validate();
  requirePositive("unstretchedLength [m]", unstretchedLength);
  requireRange("segmentCount [-]", segmentCount, 1, true, 100000, true);
  const int n = segmentCount;
  m_segmentLength = unstretchedLength / n;
  m_internalDamping = properties.effectiveInternalDamping(m_segmentLength);
  m_submergedWeightPerLength = properties.submergedWeightPerLength(environment.waterDensity, environment.gravity);
  m_nodeMass.assign(n + 1, 0.0);
  m_nodeLength.assign(n + 1, 0.0);
  for (int i = 0; i <= n; ++i) {
    m_nodeLength[i] = (i == 0 || i == n) ? 0.5 * m_segmentLength : m_segmentLength;
    m_nodeMass[i] = properties.massPerLength * m_nodeLength[i];
  }
  m_position.assign(n + 1, Eigen::Vector3d::Zero());
  for (int i = 0; i <= n; ++i) m_position[i] = Eigen::Vector3d(m_segmentLength * i, 0, 0);
  m_velocity.assign(n + 1, Eigen::Vector3d::Zero());
  m_stickPoint.assign(n + 1, Eigen::Vector2d::Zero());
  m_onSeabed.assign(n + 1, 0);
  m_segmentForce.assign(n, Eigen::Vector3d::Zero());
  m_segmentTension.assign(n, 0.0);
  m_tangent.assign(n + 1, Eigen::Vector3d::UnitX());
  m_force.assign(n + 1, Eigen::Vector3d::Zero());
  m_seabedNormalForce.assign(n + 1, 0.0);
}

void LumpedMassLine::setShape(const std::vector<Eigen::Vector3d>& positions) {
  if (static_cast<int>(positions.size()) != nodeCount())
    throw std::invalid_argument("LumpedMassLine::setShape: " + std::to_string(positions.size()) +
                                " positions for " + std::to_string(nodeCount()) + " nodes");
  m_position = positions;
  m_forcesCurrent = false;
  for (auto& v : m_velocity) v.setZero();
  std::fill(m_onSeabed.begin(), m_onSeabed.end(), 0);
  computeForces();
}

void LumpedMassLine::setCatenaryShape(const Eigen::Vector3d& anchor, const Eigen::Vector3d& fairlead) {
  const Eigen::Vector3d d = fairlead - anchor;
  const double xSpan = std::hypot(d.x(), d.y());
  CatenaryLine c;
  c.unstretchedLength = m_unstretchedLength;
  c.submergedWeightPerLength = m_submergedWeightPerLength;
  c.axialStiffness = m_properties.axialStiffness;
  c.maximumStrain = m_properties.maximumStrain;
  c.anchorOnSeabed = anchor.z() <= m_environment.seabedLevel() + 1e-6 * m_unstretchedLength;
  const CatenarySolution s = solveCatenary(c, xSpan, d.z());
  std::vector<double> arc(nodeCount()), xs, zs;
  for (int i = 0; i <= m_segmentCount; ++i) arc[i] = m_segmentLength * i;
  catenaryShape(c, s, arc, xs, zs);
  const Eigen::Vector3d dir = Eigen::Vector3d(d.x() / xSpan, d.y() / xSpan, 0.0);
  std::vector<Eigen::Vector3d> p(nodeCount());
  for (int i = 0; i <= m_segmentCount; ++i) p[i] = anchor + dir * xs[i] + Eigen::Vector3d(0, 0, zs[i]);
  p.front() = anchor;
  p.back() = fairlead;
  setShape(p);
}

void LumpedMassLine::setEndCondition(LineEnd end, EndCondition condition) {
  m_endCondition[static_cast<int>(end)] = condition;
  m_forcesCurrent = false;
  if (condition == EndCondition::Fixed) m_velocity[endNode(end)].setZero();
}

void LumpedMassLine::setEndKinematics(LineEnd end, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  const int i = endNode(end);
  if (m_position[i] == position && m_velocity[i] == velocity) return;
  m_position[i] = position;
  m_velocity[i] = velocity;
  m_forcesCurrent = false;
}

void LumpedMassLine::setEndExternalForce(LineEnd end, const Eigen::Vector3d& force) {
  m_endExternalForce[static_cast<int>(end)] = force;
  m_forcesCurrent = false;
}

void LumpedMassLine::setSettlingDampingRate(double rate) {
  requireNonNegative("settlingDampingRate [1/s]", rate);
  m_settlingDampingRate = rate;
  m_forcesCurrent = false;
}

bool LumpedMassLine::isIntegrated(int node) const {
  if (node == 0) return m_endCondition[0] == EndCondition::Free;
  if (node == m_segmentCount) return m_endCondition[1] == EndCondition::Free;
  return true;
}

void LumpedMassLine::computeForces() {
  const int n = m_segmentCount;
  const double l = m_segmentLength, ea = m_properties.axialStiffness;
  const double d = m_properties.diameter, rhoW = m_environment.waterDensity;
  // segments: tension-only spring plus internal damping on the strain rate (MoorDyn applies the
  // damping whether or not the segment is taut)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d dr = m_position[i + 1] - m_position[i];
    const double stretched = dr.norm();
    const Eigen::Vector3d q = stretched > 0 ? Eigen::Vector3d(dr / stretched) : Eigen::Vector3d::UnitX();
    const double rate = q.dot(m_velocity[i + 1] - m_velocity[i]);  // dl*/dt [m/s]
    const double tension = stretched > l ? ea * (stretched / l - 1.0) : 0.0;
    m_segmentTension[i] = tension;
    m_segmentForce[i] = (tension + m_internalDamping * rate / l) * q;
  }
  // node tangents
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector3d dr = m_position[std::min(i + 1, n)] - m_position[std::max(i - 1, 0)];
    const double len = dr.norm();
    m_tangent[i] = len > 0 ? Eigen::Vector3d(dr / len) : Eigen::Vector3d::UnitX();
  }
  const Eigen::Vector3d current(m_environment.currentVelocityX, m_environment.currentVelocityY, 0.0);
  const double zb = m_environment.seabedLevel();
  const double mu = m_environment.seabedFrictionCoefficient;
  for (int i = 0; i <= n; ++i) {
    const double li = m_nodeLength[i];
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    if (i < n) f += m_segmentForce[i];
    if (i > 0) f -= m_segmentForce[i - 1];
    // submerged weight
    f.z() -= m_submergedWeightPerLength * li;
    // Morison drag on the velocity relative to the current
    const Eigen::Vector3d& q = m_tangent[i];
    const Eigen::Vector3d rel = current - m_velocity[i];
    const Eigen::Vector3d relTangential = rel.dot(q) * q;
    const Eigen::Vector3d relNormal = rel - relTangential;
    f += 0.5 * rhoW * m_properties.normalDragCoefficient * d * li * relNormal.norm() * relNormal;
    f += 0.5 * rhoW * m_properties.tangentialDragCoefficient * M_PI * d * li * relTangential.norm() * relTangential;
    // seabed contact
    m_seabedNormalForce[i] = 0.0;
    const Eigen::Vector3d& r = m_position[i];
    if (r.z() < zb) {
      const double area = d * li;
      const double normal = ((zb - r.z()) * m_environment.seabedStiffness - m_velocity[i].z() * m_environment.seabedDamping) * area;
      f.z() += normal;
      m_seabedNormalForce[i] = normal;
      const double cap = mu * std::max(normal, 0.0);
      const Eigen::Vector2d vxy = m_velocity[i].head<2>();
      Eigen::Vector2d friction = Eigen::Vector2d::Zero();
      if (mu > 0) {
        if (m_environment.frictionModel == SeabedFrictionModel::StickSlip) {
          const double kt = m_environment.seabedTangentialStiffness * area;
          const double ct = m_environment.seabedDamping * area;
          if (!m_onSeabed[i]) m_stickPoint[i] = r.head<2>();
          friction = -kt * (r.head<2>() - m_stickPoint[i]) - ct * vxy;
          const double magnitude = friction.norm();
          if (magnitude > cap) {
            // sliding: sit on the friction cone and move the stick point along
            friction *= cap / magnitude;
            m_stickPoint[i] = r.head<2>() + friction / kt;
          }
        } else {
          const double speed = vxy.norm();
          if (speed > 0) {
            double magnitude = speed * mu * m_environment.frictionDamping;
            if (magnitude > m_environment.staticDynamicFrictionScale * cap) magnitude = cap;
            friction = -magnitude * vxy / speed;
          }
        }
      }
      f.head<2>() += friction;
      m_onSeabed[i] = 1;
    } else {
      m_onSeabed[i] = 0;
    }
    if (m_settlingDampingRate > 0 && isIntegrated(i)) f -= m_settlingDampingRate * m_nodeMass[i] * m_velocity[i];
    if (i == 0) f += m_endExternalForce[0];
    if (i == n) f += m_endExternalForce[1];
    m_force[i] = f;
  }
  m_forcesCurrent = true;
}

Eigen::Vector3d LumpedMassLine::acceleration(int i) const {
  // mass matrix m I + rho V (Ca_n (I - q q^T) + Ca_t q q^T), inverted in closed form
  const double volume = m_properties.crossSectionArea() * m_nodeLength[i];
  const double rhoW = m_environment.waterDensity;
  const double normalMass = m_nodeMass[i] + rhoW * volume * m_properties.normalAddedMassCoefficient;
  const double tangentialMass = m_nodeMass[i] + rhoW * volume * m_properties.tangentialAddedMassCoefficient;
  const Eigen::Vector3d& q = m_tangent[i];
  const Eigen::Vector3d& f = m_force[i];
  const double fq = f.dot(q);
  return (f - fq * q) / normalMass + (fq / tangentialMass) * q;
}

const char* lineTimeSchemeName(LineTimeScheme scheme) {
  switch (scheme) {
    case LineTimeScheme::SymplecticEuler: return "symplectic Euler";
    case LineTimeScheme::Euler: return "Euler";
    case LineTimeScheme::Heun: return "Heun";
    case LineTimeScheme::RK2: return "RK2";
    case LineTimeScheme::RK4: return "RK4";
  }
  return "?";
}

void LumpedMassLine::setEndPath(LineEnd end, const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                                const Eigen::Vector3d& p1, const Eigen::Vector3d& v1) {
  const int e = static_cast<int>(end);
  m_pathStart[e][0] = p0;
  m_pathStart[e][1] = v0;
  m_pathEnd[e][0] = p1;
  m_pathEnd[e][1] = v1;
  m_hasPath[e] = true;
  setEndKinematics(end, p0, v0);
}

void LumpedMassLine::evaluateStage(double h, int from, double c, int stage) {
  for (int i = 0; i <= m_segmentCount; ++i) {
    if (isIntegrated(i)) {
      if (from >= 0) {
        m_position[i] = m_x0[i] + h * m_kx[from][i];
        m_velocity[i] = m_v0[i] + h * m_kv[from][i];
      } else {
        m_position[i] = m_x0[i];
        m_velocity[i] = m_v0[i];
      }
    }
  }
  for (int e = 0; e < 2; ++e)
    if (m_hasPath[e] && m_endCondition[e] == EndCondition::Kinematic) {
      const int n = e == 0 ? 0 : m_segmentCount;
      m_position[n] = m_pathStart[e][0] + c * (m_pathEnd[e][0] - m_pathStart[e][0]);
      m_velocity[n] = m_pathStart[e][1] + c * (m_pathEnd[e][1] - m_pathStart[e][1]);
    }
  computeForces();
  for (int i = 0; i <= m_segmentCount; ++i)
    if (isIntegrated(i)) {
      m_kx[stage][i] = m_velocity[i];
      m_kv[stage][i] = acceleration(i);
    }
}

void LumpedMassLine::stepRungeKutta(double dt) {
  const int n = m_segmentCount;
  if (m_x0.size() != std::size_t(n + 1)) {  // first use (construction leaves them empty for the default scheme)
    m_x0.resize(n + 1);
    m_v0.resize(n + 1);
    for (int k = 0; k < 4; ++k) m_kx[k].assign(n + 1, Eigen::Vector3d::Zero()), m_kv[k].assign(n + 1, Eigen::Vector3d::Zero());
  }
  m_x0 = m_position;
  m_v0 = m_velocity;
  // stages: derivatives at the listed states; then x = x0 + dt sum(b_k k_k)
  switch (m_scheme) {
    case LineTimeScheme::Euler: evaluateStage(0, -1, 0.0, 0); break;
    case LineTimeScheme::Heun:
      evaluateStage(0, -1, 0.0, 0);
      evaluateStage(dt, 0, 1.0, 1);
      break;
    case LineTimeScheme::RK2:
      evaluateStage(0, -1, 0.0, 0);
      evaluateStage(0.5 * dt, 0, 0.5, 1);
      break;
    case LineTimeScheme::RK4:
      evaluateStage(0, -1, 0.0, 0);
      evaluateStage(0.5 * dt, 0, 0.5, 1);
      evaluateStage(0.5 * dt, 1, 0.5, 2);
      evaluateStage(dt, 2, 1.0, 3);
      break;
    case LineTimeScheme::SymplecticEuler: break;
  }
  for (int i = 0; i <= n; ++i) {
    if (!isIntegrated(i)) continue;
    Eigen::Vector3d dx, dv;
    switch (m_scheme) {
      case LineTimeScheme::Euler: dx = m_kx[0][i], dv = m_kv[0][i]; break;
      case LineTimeScheme::Heun: dx = 0.5 * (m_kx[0][i] + m_kx[1][i]), dv = 0.5 * (m_kv[0][i] + m_kv[1][i]); break;
      case LineTimeScheme::RK2: dx = m_kx[1][i], dv = m_kv[1][i]; break;
      default:
        dx = (m_kx[0][i] + 2.0 * m_kx[1][i] + 2.0 * m_kx[2][i] + m_kx[3][i]) / 6.0;
        dv = (m_kv[0][i] + 2.0 * m_kv[1][i] + 2.0 * m_kv[2][i] + m_kv[3][i]) / 6.0;
    }
    m_position[i] = m_x0[i] + dt * dx;
    m_velocity[i] = m_v0[i] + dt * dv;
    if (!std::isfinite(m_position[i].x() + m_position[i].y() + m_position[i].z()))
      throw std::runtime_error("lumped-mass line: node " + std::to_string(i) + " position is not finite (" +
                               lineTimeSchemeName(m_scheme) + ", time step above the stable step?)");
  }
  // the kinematic ends at the step's end
  for (int e = 0; e < 2; ++e) {
    if (m_hasPath[e] && m_endCondition[e] == EndCondition::Kinematic) {
      const int k = e == 0 ? 0 : n;
      m_position[k] = m_pathEnd[e][0];
      m_velocity[k] = m_pathEnd[e][1];
    }
    m_hasPath[e] = false;
  }
  m_forcesCurrent = false;
}

void LumpedMassLine::step(double dt) {
  if (m_scheme != LineTimeScheme::SymplecticEuler) {
    stepRungeKutta(dt);
    return;
  }
  updateForces();
  m_forcesCurrent = false;
  for (int i = 0; i <= m_segmentCount; ++i) {
    if (!isIntegrated(i)) continue;
    const Eigen::Vector3d a = acceleration(i);
    m_velocity[i] += dt * a;
    m_position[i] += dt * m_velocity[i];
    if (!std::isfinite(m_position[i].x() + m_position[i].y() + m_position[i].z()))
      throw std::runtime_error("lumped-mass line: node " + std::to_string(i) +
                               " position is not finite (time step above the stable step?)");
  }
}

double LumpedMassLine::stableTimeStep() const {
  // highest mode: neighbouring nodes in antiphase, stiffness 4k (+ seabed), damping 4c (+ seabed).
  // Symplectic Euler with explicit damping is stable for dt < (2/omega)(sqrt(1 + zeta^2) - zeta).
  const double l = m_segmentLength;
  const double k = m_properties.axialStiffness / l, c = m_internalDamping / l;
  const double area = m_properties.diameter * l;
  const double kb = m_environment.seabedStiffness * area, cb = m_environment.seabedDamping * area;
  const double kt = m_environment.frictionModel == SeabedFrictionModel::StickSlip &&
                            m_environment.seabedFrictionCoefficient > 0
                        ? m_environment.seabedTangentialStiffness * area
                        : 0.0;
  const double ct = kt > 0 ? cb : 0.0;
  // an inner node with its smaller added mass (an end node has half the mass and half the springs)
  const double mass = m_properties.massPerLength * l +
                      m_environment.waterDensity * m_properties.crossSectionArea() * l *
                          std::min(m_properties.tangentialAddedMassCoefficient, m_properties.normalAddedMassCoefficient);
  const double stiffness = 4 * k + kb + kt;
  const double damping = 4 * c + cb + ct + m_settlingDampingRate * mass;
  const double omega = std::sqrt(stiffness / mass);
  const double zeta = damping / (2 * mass * omega);
  if (m_scheme == LineTimeScheme::SymplecticEuler) return 0.5 * (2.0 / omega) * (std::sqrt(1 + zeta * zeta) - zeta);
  // an explicit scheme: the largest h with |R(h lambda)| <= 1 for the mode's eigenvalues lambda =
  // omega (-zeta +- sqrt(zeta^2 - 1)), R the scheme's stability polynomial (Heun and RK2 share one)
  const int order = m_scheme == LineTimeScheme::Euler ? 1 : m_scheme == LineTimeScheme::RK4 ? 4 : 2;
  const std::complex<double> root = std::sqrt(std::complex<double>(zeta * zeta - 1.0, 0.0));
  const std::complex<double> lambdas[2] = {omega * (-zeta + root), omega * (-zeta - root)};
  auto stable = [&](double h) {
    for (const auto& l : lambdas) {
      const std::complex<double> z = h * l;
      std::complex<double> r = 1.0, term = 1.0;
      for (int k = 1; k <= order; ++k) r += (term *= z / double(k));
      if (std::abs(r) > 1.0 + 1e-12) return false;
    }
    return true;
  };
  double lo = 0.0, hi = 4.0 / omega;  // RK4 reaches 2.83 / omega on the imaginary axis, 2.79 / omega on the real
  if (stable(hi)) return 0.5 * hi;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  if (!(lo > 0.0))
    throw ParameterError(std::string("time scheme ") + lineTimeSchemeName(m_scheme) + ": the line's highest mode " +
                         "(omega " + std::to_string(omega) + " rad/s, damping ratio " + std::to_string(zeta) +
                         ") is unstable at every step; give the line internal damping (BA) or another tScheme");
  return 0.5 * lo;
}

Eigen::Vector3d LumpedMassLine::endForce(LineEnd end) const {
  const int i = endNode(end);
  return m_force[i] - (i == 0 ? m_endExternalForce[0] : m_endExternalForce[1]);
}

double LumpedMassLine::kineticEnergy() const {
  double e = 0;
  for (int i = 0; i <= m_segmentCount; ++i) e += 0.5 * m_nodeMass[i] * m_velocity[i].squaredNorm();
  return e;
}

void LumpedMassLine::saveState(StateWriter& out) const {
  out.tag("line");
  for (int e = 0; e < 2; ++e) {
    out.write(std::int32_t(m_endCondition[e]));
    out.write(m_endExternalForce[e]);
  }
  out.write(m_settlingDampingRate);
  out.write(std::uint8_t(m_forcesCurrent));
  out.writeVector(m_position);
  out.writeVector(m_velocity);
  out.writeVector(m_stickPoint);
  out.writeVector(m_onSeabed);
  out.writeVector(m_segmentForce);
  out.writeVector(m_segmentTension);
  out.writeVector(m_tangent);
  out.writeVector(m_force);
  out.writeVector(m_seabedNormalForce);
}

void LumpedMassLine::loadState(StateReader& in) {
  in.expectTag("line");
  for (int e = 0; e < 2; ++e) {
    const std::int32_t c = in.read<std::int32_t>();
    if (c < 0 || c > 2) throw CheckpointError("checkpoint is corrupt: a mooring line end condition is invalid");
    m_endCondition[e] = EndCondition(c);
    in.read(m_endExternalForce[e]);
  }
  in.read(m_settlingDampingRate);
  m_forcesCurrent = in.read<std::uint8_t>() != 0;
  const std::size_t nodes = m_position.size(), segments = m_segmentTension.size();
  in.readVector(m_position);
  in.readVector(m_velocity);
  in.readVector(m_stickPoint);
  in.readVector(m_onSeabed);
  in.readVector(m_segmentForce);
  in.readVector(m_segmentTension);
  in.readVector(m_tangent);
  in.readVector(m_force);
  in.readVector(m_seabedNormalForce);
  for (std::size_t size : {m_position.size(), m_velocity.size(), m_stickPoint.size(), m_onSeabed.size(),
                           m_tangent.size(), m_force.size(), m_seabedNormalForce.size()})
    if (size != nodes) throw CheckpointError("checkpoint does not match the scene: a mooring line's node count differs");
  if (m_segmentForce.size() != segments || m_segmentTension.size() != segments)
    throw CheckpointError("checkpoint does not match the scene: a mooring line's segment count differs");
}

}  // namespace icebond::mooring
