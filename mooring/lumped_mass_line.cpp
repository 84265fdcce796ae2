#include "mooring/lumped_mass_line.h"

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

void LumpedMassLine::step(double dt) {
  updateForces();
  m_forcesCurrent = false;
  const double rhoW = m_environment.waterDensity;
  const double area = m_properties.crossSectionArea();
  for (int i = 0; i <= m_segmentCount; ++i) {
    if (!isIntegrated(i)) continue;
    // mass matrix m I + rho V (Ca_n (I - q q^T) + Ca_t q q^T), inverted in closed form
    const double volume = area * m_nodeLength[i];
    const double normalMass = m_nodeMass[i] + rhoW * volume * m_properties.normalAddedMassCoefficient;
    const double tangentialMass = m_nodeMass[i] + rhoW * volume * m_properties.tangentialAddedMassCoefficient;
    const Eigen::Vector3d& q = m_tangent[i];
    const Eigen::Vector3d& f = m_force[i];
    const double fq = f.dot(q);
    const Eigen::Vector3d a = (f - fq * q) / normalMass + (fq / tangentialMass) * q;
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
  return 0.5 * (2.0 / omega) * (std::sqrt(1 + zeta * zeta) - zeta);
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
