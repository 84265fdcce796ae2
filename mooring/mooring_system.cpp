#include "mooring/mooring_system.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/validation.h"

namespace icebond::mooring {

namespace {

std::string lineLabel(int index) { return "line " + std::to_string(index + 1) + " "; }

}  // namespace

void MooringLineDefinition::validate(const MooringEnvironment& environment, const Eigen::Isometry3d& pose,
                                     const std::string& p) const {
  const double zb = environment.seabedLevel();
  properties.validate();
  requirePositive(p + "unstretchedLength [m]", unstretchedLength);
  requireRange(p + "segmentCount [-]", segmentCount, 1, true, 100000, true);
  requireRange(p + "anchor z [m]", anchor.z(), zb - 1e-9 * environment.waterDepth, true, 0.0, true);
  const Eigen::Vector3d f = pose * fairlead;
  requireRange(p + "fairlead z (world, hull at its initial pose) [m]", f.z(), zb, false,
               std::numeric_limits<double>::max(), true);
  if (!(failure.time > 0)) requirePositive(p + "failure time [s]", failure.time);
  if (!(failure.tension > 0)) requirePositive(p + "failure tension [N]", failure.tension);
  requirePositive(p + "submerged weight per length [N/m]",
                  properties.submergedWeightPerLength(environment.waterDensity, environment.gravity));
}

void MooringSystemConfig::validate(const Eigen::Isometry3d& pose) const {
  environment.validate();
  if (lines.empty()) throw ParameterError("parameter 'lines' = 0 lines is out of range: allowed [1, inf)");
  requireNonNegative("maximumLineTimeStep [s]", maximumLineTimeStep);
  requireRange("catenarySeabedFrictionCoefficient [-]", catenarySeabedFrictionCoefficient, 0.0, true, 10.0, true);
  // the stick points of stick-slip friction move at every force evaluation: one per step only
  if (timeScheme != LineTimeScheme::SymplecticEuler && environment.frictionModel == SeabedFrictionModel::StickSlip &&
      environment.seabedFrictionCoefficient > 0)
    throw ParameterError(std::string("time scheme ") + lineTimeSchemeName(timeScheme) +
                         " with stick-slip seabed friction: allowed only with symplectic Euler (MoorDyn files use "
                         "saturated-damping friction, which any scheme takes)");
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i].validate(environment, pose, lineLabel(static_cast<int>(i)));
}

MooringSystem::MooringSystem(MooringSystemConfig config, const Eigen::Isometry3d& initialPose)
    : m_config(std::move(config)), m_lastPose(initialPose) {
  m_config.validate(initialPose);
  const int n = lineCount();
  m_lines.reserve(n);
  double step = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const auto& d = m_config.lines[i];
    m_lines.emplace_back(d.properties, m_config.environment, d.unstretchedLength, d.segmentCount);
    auto& line = m_lines.back();
    try {
      line.setCatenaryShape(d.anchor, initialPose * d.fairlead);
    } catch (const ParameterError& e) {
      throw ParameterError(lineLabel(i) + e.what());
    }
    line.setEndCondition(LineEnd::A, EndCondition::Fixed);
    line.setEndCondition(LineEnd::B, EndCondition::Kinematic);
    line.setTimeScheme(m_config.timeScheme);
    try {
      step = std::min(step, line.stableTimeStep());
    } catch (const ParameterError& e) {
      throw ParameterError(lineLabel(i) + e.what());
    }
  }
  if (m_config.maximumLineTimeStep > 0) step = std::min(step, m_config.maximumLineTimeStep);
  m_lineTimeStep = step;
  m_topTension.assign(n, 0.0);
  m_failed.assign(n, 0);
  const auto s = staticSolutions(initialPose);
  for (int i = 0; i < n; ++i) m_topTension[i] = s[i].topTension();
}

CatenaryLine MooringSystem::catenaryLine(int i) const {
  const auto& d = m_config.lines[i];
  CatenaryLine c;
  c.unstretchedLength = d.unstretchedLength;
  c.submergedWeightPerLength = d.properties.submergedWeightPerLength(m_config.environment.waterDensity,
                                                                     m_config.environment.gravity);
  c.axialStiffness = d.properties.axialStiffness;
  c.seabedFrictionCoefficient = m_config.catenarySeabedFrictionCoefficient;
  c.maximumStrain = d.properties.maximumStrain;
  c.anchorOnSeabed = d.anchor.z() <= m_config.environment.seabedLevel() + 1e-6 * d.unstretchedLength;
  return c;
}

Eigen::Vector3d MooringSystem::fairleadWorld(int i, const Eigen::Isometry3d& pose) const {
  return pose * m_config.lines[i].fairlead;
}

Eigen::Vector3d MooringSystem::fairleadVelocity(int i, const HullState& state) const {
  const Eigen::Vector3d arm = fairleadWorld(i, state.pose) - state.pose.translation();
  return state.velocity.head<3>() + state.velocity.tail<3>().cross(arm);
}

void MooringSystem::linePolyline(int i, std::vector<Eigen::Vector3d>& points, std::vector<double>& tension,
                                 int catenaryPoints) const {
  points.clear();
  tension.clear();
  if (m_config.model == MooringModel::LumpedMass) {
    const LumpedMassLine& line = m_lines[i];
    const int last = line.segmentCount() - 1;
    for (int k = 0; k < line.nodeCount(); ++k) {
      points.push_back(line.nodePosition(k));
      tension.push_back(0.5 * (line.segmentTension(std::max(0, k - 1)) + line.segmentTension(std::min(last, k))));
    }
    return;
  }
  if (m_failed[i]) return;
  requireRange("catenary polyline points", catenaryPoints, 2, true, 1e6, true);
  const CatenaryLine c = catenaryLine(i);
  const Eigen::Vector3d anchor = m_config.lines[i].anchor, d = fairleadWorld(i, m_lastPose) - anchor;
  const double span = std::hypot(d.x(), d.y());
  const CatenarySolution sol = solveCatenary(c, span, d.z());
  std::vector<double> s(catenaryPoints), x, z;
  for (int k = 0; k < catenaryPoints; ++k) s[k] = c.unstretchedLength * k / (catenaryPoints - 1);
  catenaryShape(c, sol, s, x, z, &tension);
  for (int k = 0; k < catenaryPoints; ++k)
    points.push_back(anchor + Eigen::Vector3d(d.x() / span * x[k], d.y() / span * x[k], z[k]));
}

std::vector<CatenarySolution> MooringSystem::staticSolutions(const Eigen::Isometry3d& pose) const {
  std::vector<CatenarySolution> out(lineCount());
  for (int i = 0; i < lineCount(); ++i) {
    const Eigen::Vector3d d = fairleadWorld(i, pose) - m_config.lines[i].anchor;
    out[i] = solveCatenary(catenaryLine(i), std::hypot(d.x(), d.y()), d.z());
  }
  return out;
}

Vector6d MooringSystem::staticWrench(const Eigen::Isometry3d& pose) const {
  Vector6d w = Vector6d::Zero();
  const auto sols = staticSolutions(pose);
  for (int i = 0; i < lineCount(); ++i) {
    if (m_failed[i]) continue;
    const Eigen::Vector3d p = fairleadWorld(i, pose);
    const Eigen::Vector3d d = p - m_config.lines[i].anchor;
    const double span = std::hypot(d.x(), d.y());
    // H towards the anchor, V downwards
    const Eigen::Vector3d f(-sols[i].horizontalForce * d.x() / span, -sols[i].horizontalForce * d.y() / span,
                            -sols[i].verticalForce);
    w.head<3>() += f;
    w.tail<3>() += (p - pose.translation()).cross(f);
  }
  return w;
}

Matrix6d MooringSystem::stiffness(const Eigen::Isometry3d& pose, double dx, double da) const {
  Matrix6d k;
  for (int j = 0; j < 6; ++j) {
    Eigen::Isometry3d plus = pose, minus = pose;
    const double h = j < 3 ? dx : da;
    if (j < 3) {
      plus.translation()(j) += h;
      minus.translation()(j) -= h;
    } else {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(j - 3);
      plus.linear() = Eigen::AngleAxisd(h, axis).toRotationMatrix() * pose.linear();
      minus.linear() = Eigen::AngleAxisd(-h, axis).toRotationMatrix() * pose.linear();
    }
    k.col(j) = -(staticWrench(plus) - staticWrench(minus)) / (2 * h);
  }
  return k;
}

Vector6d MooringSystem::wrench(const HullState& state) {
  m_lastPose = state.pose;
  Vector6d w = Vector6d::Zero();
  if (m_config.model == MooringModel::QuasiStaticCatenary) {
    const auto sols = staticSolutions(state.pose);
    for (int i = 0; i < lineCount(); ++i) m_topTension[i] = m_failed[i] ? 0.0 : sols[i].topTension();
    return staticWrench(state.pose);
  }
  for (int i = 0; i < lineCount(); ++i) {
    auto& line = m_lines[i];
    if (m_failed[i]) {
      m_topTension[i] = 0.0;
      continue;
    }
    // usually the state advance() ended on: then the forces evaluated there are reused
    line.setEndKinematics(LineEnd::B, fairleadWorld(i, state.pose), fairleadVelocity(i, state));
    line.updateForces();
    const Eigen::Vector3d f = line.endForce(LineEnd::B);
    m_topTension[i] = f.norm();
    w.head<3>() += f;
    w.tail<3>() += (fairleadWorld(i, state.pose) - state.pose.translation()).cross(f);
  }
  return w;
}

void MooringSystem::advance(const HullState& start, const HullState& end, double dt) {
  requirePositive("mooring advance dt [s]", dt);
  m_lastPose = end.pose;
  if (m_config.model == MooringModel::QuasiStaticCatenary) {
    const auto sols = staticSolutions(end.pose);
    for (int i = 0; i < lineCount(); ++i) m_topTension[i] = m_failed[i] ? 0.0 : sols[i].topTension();
    checkFailures(end.time);
    return;
  }
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / m_lineTimeStep - 1e-9)));
  const double h = dt / substeps;
  for (int i = 0; i < lineCount(); ++i) {
    auto& line = m_lines[i];
    const bool driven = !m_failed[i];
    // fairlead position and velocity interpolated linearly between the start and end hull states
    const Eigen::Vector3d p0 = fairleadWorld(i, start.pose), p1 = fairleadWorld(i, end.pose);
    const Eigen::Vector3d v0 = fairleadVelocity(i, start), v1 = fairleadVelocity(i, end);
    const bool stages = m_config.timeScheme != LineTimeScheme::SymplecticEuler;
    for (int k = 0; k < substeps; ++k) {
      const double a = static_cast<double>(k) / substeps;
      if (driven && stages) {  // the Runge-Kutta stages see the fairlead at their own times
        const double b = static_cast<double>(k + 1) / substeps;
        line.setEndPath(LineEnd::B, p0 + (p1 - p0) * a, v0 + (v1 - v0) * a, p0 + (p1 - p0) * b, v0 + (v1 - v0) * b);
      } else if (driven) {
        line.setEndKinematics(LineEnd::B, p0 + (p1 - p0) * a, v0 + (v1 - v0) * a);
      }
      line.step(h);
    }
    if (driven) line.setEndKinematics(LineEnd::B, p1, v1);
    line.updateForces();
    m_topTension[i] = driven ? line.endForce(LineEnd::B).norm() : 0.0;
  }
  checkFailures(end.time);
}

void MooringSystem::checkFailures(double time) {
  for (int i = 0; i < lineCount(); ++i) {
    if (m_failed[i]) continue;
    const auto& f = m_config.lines[i].failure;
    if (time >= f.time)
      failLine(i, time, "time");
    else if (m_topTension[i] > f.tension)
      failLine(i, time, "tension");
  }
}

void MooringSystem::failLine(int i, double time, const std::string& reason) {
  if (m_failed[i]) return;
  m_events.push_back(LineFailureEvent{i, time, m_topTension[i], reason});
  m_failed[i] = 1;
  m_lines[i].setEndCondition(LineEnd::B, EndCondition::Free);
  m_topTension[i] = 0.0;
}

void MooringSystem::settle(const Eigen::Isometry3d& pose, double duration, double dampingRate,
                           const std::function<void(double)>& progress) {
  requireNonNegative("settle duration [s]", duration);
  for (int i = 0; i < lineCount(); ++i) {
    auto& line = m_lines[i];
    line.setSettlingDampingRate(dampingRate);
    if (!m_failed[i]) line.setEndKinematics(LineEnd::B, fairleadWorld(i, pose), Eigen::Vector3d::Zero());
    // the settling damping lowers the stable step a little
    const double h = std::min(m_lineTimeStep, line.stableTimeStep());
    const int steps = static_cast<int>(std::ceil(duration / h));
    for (int k = 0; k < steps; ++k) {
      line.step(h);
      if (progress && k % 4096 == 0) progress((double(i) + double(k) / steps) / lineCount());
    }
    line.setSettlingDampingRate(0.0);
    line.computeForces();
    m_topTension[i] = m_failed[i] ? 0.0 : line.endForce(LineEnd::B).norm();
  }
  m_lastPose = pose;
}

std::vector<std::string> MooringSystem::columns() const {
  std::vector<std::string> c;
  for (int i = 0; i < lineCount(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "tension_line%02d_N", i + 1);
    c.emplace_back(name);
  }
  return c;
}

std::vector<double> MooringSystem::values() const { return m_topTension; }

void MooringSystem::saveState(StateWriter& out) const {
  out.tag("mooring");
  out.write(std::uint64_t(m_lines.size()));
  for (const auto& line : m_lines) line.saveState(out);
  out.writeVector(m_topTension);
  out.writeVector(m_failed);
  out.write(m_lastPose);
  out.write(std::uint64_t(m_events.size()));
  for (const auto& e : m_events) {
    out.write(std::int32_t(e.line));
    out.write(e.time);
    out.write(e.tension);
    out.writeString(e.reason);
  }
}

void MooringSystem::loadState(StateReader& in) {
  in.expectTag("mooring");
  in.expectCount("mooring lines", m_lines.size());
  for (auto& line : m_lines) line.loadState(in);
  in.readVector(m_topTension);
  in.readVector(m_failed);
  if (m_topTension.size() != m_lines.size() || m_failed.size() != m_lines.size())
    throw CheckpointError("checkpoint is corrupt: mooring line arrays differ in length");
  in.read(m_lastPose);
  const std::uint64_t events = in.read<std::uint64_t>();
  if (events > m_lines.size()) throw CheckpointError("checkpoint is corrupt: more line failures than lines");
  m_events.clear();
  for (std::uint64_t k = 0; k < events; ++k) {
    LineFailureEvent e;
    e.line = in.read<std::int32_t>();
    in.read(e.time);
    in.read(e.tension);
    e.reason = in.readString();
    m_events.push_back(e);
  }
}

}  // namespace icebond::mooring
