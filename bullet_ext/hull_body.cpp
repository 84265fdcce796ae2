#include "bullet_ext/hull_body.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include <cmath>

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/cone_frustum_shape.h"
#include "common/validation.h"

namespace icebond::btx {

HullShape::HullShape(const hydro::HullProfile& profile, int segments) : btCompoundShape(false) {
  if (segments != 0) requireRange("hull circle segments", segments, 8, true, 4096, true);
  const auto& st = profile.stations();
  // polygon vertex radius that makes the mean of inscribed and circumscribed radii equal to r
  const double vertexScale = 2.0 / (1.0 + std::cos(M_PI / segments));
  for (std::size_t i = 1; i < st.size(); ++i) {
    const double z0 = st[i - 1].z, z1 = st[i].z, r0 = st[i - 1].radius, r1 = st[i].radius;
    btTransform local;
    local.setIdentity();
    std::unique_ptr<btCollisionShape> child;
    if (r0 == r1) {
      local.setOrigin(btVector3(0, 0, 0.5 * (z0 + z1)));
      child = std::make_unique<btCylinderShapeZ>(btVector3(r0, r0, 0.5 * (z1 - z0)));
    } else if (segments == 0) {
      // exact frustum (analytic sphere distance in shape_contact.cpp)
      local.setOrigin(btVector3(0, 0, 0.5 * (z0 + z1)));
      child = std::make_unique<ConeFrustumShape>(r0, r1, 0.5 * (z1 - z0));
    } else {
      auto hull = std::make_unique<btConvexHullShape>();
      // Bullet inflates the hull by its margin along the surface normal: offset the cone line inwards
      // by the margin along its normal (radially margin * sqrt(1 + slope^2)) and the end planes by margin
      const double margin = hull->getMargin();
      const double slope = (r1 - r0) / (z1 - z0);
      const double radialOffset = margin * std::sqrt(1.0 + slope * slope);
      for (int end = 0; end < 2; ++end) {
        const double z = end == 0 ? z0 + margin : z1 - margin;
        const double r = std::max(1e-3, (r0 + slope * (z - z0) - radialOffset) * vertexScale);
        for (int k = 0; k < segments; ++k) {
          const double a = 2.0 * M_PI * k / segments;
          hull->addPoint(btVector3(r * std::cos(a), r * std::sin(a), z), false);
        }
      }
      hull->recalcLocalAabb();
      child = std::move(hull);
    }
    addChildShape(local, child.get());
    m_children.push_back(std::move(child));
  }
}

HullShape::HullShape(const std::vector<Eigen::Vector3d>& points) : btCompoundShape(false) {
  if (points.size() < 4) throw ParameterError("hull convex mesh: needs at least 4 points");
  auto hull = std::make_unique<btConvexHullShape>();
  hull->setMargin(1e-3);  // Bullet grows the hull by its margin: keep the surface within 1 mm
  for (const auto& p : points) hull->addPoint(btVector3(p.x(), p.y(), p.z()), false);
  hull->recalcLocalAabb();
  btTransform local;
  local.setIdentity();
  addChildShape(local, hull.get());
  m_children.push_back(std::move(hull));
}

HullShape::~HullShape() {
  while (getNumChildShapes() > 0) removeChildShapeByIndex(getNumChildShapes() - 1);
}

HullBody& HullBody::create(IceWorld& world, HullBodyDef def) {
  std::unique_ptr<HullBody> body(new HullBody(world, std::move(def)));
  HullBody& ref = *body;
  world.addParticipant(std::move(body));
  return ref;
}

HullBody::HullBody(IceWorld& world, HullBodyDef def)
    : m_world(&world),
      m_dynamics(def.mass, def.addedMassInfinite, world.config().particles.gravity, def.locks) {
  m_dynamics.setPosition(def.initialPosition);
  auto shape = def.convexHullPoints.empty() ? std::make_unique<HullShape>(def.profile, def.circleSegments)
                                            : std::make_unique<HullShape>(def.convexHullPoints);
  m_body = &world.createBody(std::move(shape), BodyKind::Kinematic, 0.0, toBullet(m_dynamics.state().pose),
                             def.iceMaterial);
  world.markExternallyIntegrated(*m_body);
  writeToBullet();
}

void HullBody::addLoad(std::unique_ptr<hydro::HullLoad> load) {
  if (!load) throw ParameterError("HullBody::addLoad: null load");
  m_loads.push_back(std::move(load));
}

hydro::Vector6d HullBody::restWrench(const hydro::Vector6d& position) const {
  const hydro::HullState at = hydro::restState(position, m_dynamics.state().time);
  hydro::Vector6d w = m_dynamics.weightWrench(at.pose);
  for (const auto& l : m_loads) w += l->restWrench(at);
  return w;
}

hydro::StaticEquilibrium HullBody::staticEquilibrium(const hydro::Vector6d& applied,
                                                     const hydro::StaticEquilibriumOptions& options) const {
  return hydro::solveStaticEquilibrium([this](const hydro::Vector6d& x) { return restWrench(x); }, applied,
                                       m_dynamics.state().position, options);
}

std::vector<std::string> HullBody::loadColumns() const {
  std::vector<std::string> c;
  for (const auto& l : m_loads)
    for (auto& name : l->columns()) c.push_back(name);
  return c;
}

void HullBody::loadValues(std::vector<double>& out) const {
  for (const auto& l : m_loads)
    for (double v : l->values()) out.push_back(v);
}

void HullBody::beginStep(IceWorld&, double) { m_start = m_dynamics.state(); }

void HullBody::computeLoads(IceWorld& world, double) {
  m_loadWrench.setZero();
  for (auto& l : m_loads) m_loadWrench += l->wrench(m_start);
  // ice wrench: IceWorld reports the torque about the Bullet body origin; move it to the reference point
  const Wrench ice = world.iceWrench(*m_body);
  const Eigen::Vector3d ref = m_start.pose.translation();
  const Eigen::Vector3d origin = toEigen(m_body->getWorldTransform().getOrigin());
  m_iceWrench << ice.force, ice.torqueAbout(ref, origin);
}

void HullBody::integrate(IceWorld&, double dt) {
  m_dynamics.step(m_loadWrench + m_iceWrench, dt);
  for (auto& l : m_loads) l->advance(m_start, m_dynamics.state(), dt);
  writeToBullet();
}

void HullBody::writeToBullet() {
  const hydro::HullState& s = m_dynamics.state();
  const btTransform t = toBullet(s.pose);
  m_body->setWorldTransform(t);
  m_body->setInterpolationWorldTransform(t);
  // the body origin is the reference point: its velocity is the reference point's
  m_body->setLinearVelocity(toBullet(Eigen::Vector3d(s.velocity.head<3>())));
  m_body->setAngularVelocity(toBullet(Eigen::Vector3d(s.velocity.tail<3>())));
  m_body->setInterpolationLinearVelocity(m_body->getLinearVelocity());
  m_body->setInterpolationAngularVelocity(m_body->getAngularVelocity());
}

void HullBody::saveState(StateWriter& out) const {
  m_dynamics.saveState(out);
  hydro::saveHullState(out, m_start);
  out.write(m_loadWrench);
  out.write(m_iceWrench);
  out.write(std::uint64_t(m_loads.size()));
  for (const auto& l : m_loads) {
    out.tag(l->name().substr(0, 60).c_str());
    l->saveState(out);
  }
}

void HullBody::loadState(StateReader& in) {
  m_dynamics.loadState(in);
  hydro::loadHullState(in, m_start);
  in.read(m_loadWrench);
  in.read(m_iceWrench);
  in.expectCount("hull loads", m_loads.size());
  for (auto& l : m_loads) {
    in.expectTag(l->name().substr(0, 60).c_str());
    l->loadState(in);
  }
}

}  // namespace icebond::btx
