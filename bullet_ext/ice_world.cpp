#include "bullet_ext/ice_world.h"

#include <iostream>

#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/shape_contact.h"
#include "ice/chunked_force_sum.h"
#include "ice/surface_contact_batch.h"
#include "common/validation.h"

namespace icebond::btx {

void IceWorldConfig::validate() const {
  requireRange("dt", timeStep, 0.0, false, 10.0, true);
  particles.validate();
  if (finiteCheckInterval < 0) throw ParameterError("parameter 'finite-check-interval' must be >= 0");
}

const char* PhaseTimings::name(int phase) {
  static const char* names[] = {"particles", "bodies", "participants", "integrate", "bullet", "commit"};
  return phase >= 0 && phase < Count ? names[phase] : "?";
}

detail::BulletCore::BulletCore()
    : collisionConfiguration(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher(std::make_unique<btCollisionDispatcher>(collisionConfiguration.get())),
      broadphase(std::make_unique<btDbvtBroadphase>()),
      solver(std::make_unique<btSequentialImpulseConstraintSolver>()) {}

// A Bullet body that touches ice: its flattened shape leaves, contact history and wrench.
struct IceWorld::IceBody {
  struct Leaf {
    const btCollisionShape* shape;
    btTransform local;  // leaf shape -> body frame
  };
  btRigidBody* body = nullptr;
  ice::Material material;
  std::vector<ice::HertzPairMaterial> pair;  // per particle material
  std::vector<Leaf> leaves;
  Wrench wrench;
  std::size_t contacts = 0;
  // Tangential-spring history, O(contacts) per step with no sort and no serial pass. Each thread
  // takes the candidates among its own particles (the static share integration gives it), so it
  // keeps its contacts in its own lists, reads and writes only its particles' forces and history,
  // and no cache line of them moves between cores. A list holds one step's contacts (leaf,
  // particle, spring) with, per particle, its first contact and a chain; all contacts of a
  // particle sit in one list (the one of the thread that owned it in that step).
  struct ContactList {
    std::vector<std::uint32_t> particle, leaf;
    std::vector<Eigen::Vector3d> spring;
    std::vector<std::int32_t> next;  // next contact of the same particle in this list, -1 at the end
    void clear() { particle.clear(); leaf.clear(); spring.clear(); next.clear(); }
  };
  struct ContactRef {
    std::int32_t list = -1, index = -1;  // into parts[list].previous; list -1: no contact
  };
  struct alignas(64) ThreadPart {  // one per thread of the widest team so far, a cache line apart
    ContactList previous, current;
    Wrench wrench;
    std::size_t contacts = 0;
  };
  std::vector<ThreadPart> parts;
  std::vector<ContactRef> firstContact;  // (particles) the particle's first contact of the previous step
  struct PreparedLeaf {
    PreparedShape shape;
    Eigen::Vector3d boxLo, boxHi;  // the leaf's bounding box (not set for planes)
  };
  std::vector<PreparedLeaf> prepared;  // per leaf, this step (reused: no allocation in steady state)

  Eigen::Vector3d previousSpring(std::uint32_t particleIndex, std::uint32_t leafIndex) const {
    const ContactRef first = firstContact[particleIndex];
    if (first.list < 0) return Eigen::Vector3d::Zero();
    const ContactList& list = parts[std::size_t(first.list)].previous;
    for (std::int32_t k = first.index; k >= 0; k = list.next[k])
      if (list.leaf[k] == leafIndex) return list.spring[k];
    return Eigen::Vector3d::Zero();
  }
  // Indexes list `l`'s contacts (its previous step) by particle.
  void indexList(std::size_t l) {
    ContactList& list = parts[l].previous;
    list.next.assign(list.particle.size(), -1);
    for (std::size_t k = list.particle.size(); k-- > 0;) {
      ContactRef& first = firstContact[list.particle[k]];
      list.next[k] = first.list == std::int32_t(l) ? first.index : -1;
      first = {std::int32_t(l), std::int32_t(k)};
    }
  }
  // All lists' previous contacts, concatenated in list order (checkpoints, remaps).
  template <class F>
  void forEachPrevious(F&& f) const {
    for (const ThreadPart& part : parts)
      for (std::size_t k = 0; k < part.previous.particle.size(); ++k)
        f(part.previous.particle[k], part.previous.leaf[k], part.previous.spring[k]);
  }
  // Makes `merged` the only history (list 0), indexed by particle over `particleCount` particles.
  void replaceHistory(ContactList merged, std::size_t particleCount) {
    if (parts.empty()) parts.resize(1);
    for (ThreadPart& part : parts) {
      part.previous.clear();
      part.current.clear();
    }
    parts[0].previous = std::move(merged);
    firstContact.assign(particleCount, ContactRef{});
    indexList(0);
  }
};

namespace {
void flattenShape(const btCollisionShape* shape, const btTransform& local,
                  std::vector<std::pair<const btCollisionShape*, btTransform>>& out) {
  if (shape->isCompound()) {
    const auto* compound = static_cast<const btCompoundShape*>(shape);
    for (int c = 0; c < compound->getNumChildShapes(); ++c)
      flattenShape(compound->getChildShape(c), local * compound->getChildTransform(c), out);
  } else {
    out.emplace_back(shape, local);
  }
}
}  // namespace

IceWorld::IceWorld(IceWorldConfig config)
    : detail::BulletCore(),
      btDiscreteDynamicsWorld(dispatcher.get(), broadphase.get(), solver.get(), collisionConfiguration.get()),
      m_config(std::move(config)),
      m_particles(m_config.particles) {
  m_config.validate();
  setGravity(toBullet(m_config.particles.gravity));
  m_particles.addRemapListener(
      [this](const ice::IndexMap& oldToNew, std::size_t newCount) { remapContactHistory(oldToNew, newCount); });
}

IceWorld::~IceWorld() {
  for (auto& b : m_ownedBodies) removeRigidBody(b.get());
}

btRigidBody& IceWorld::createBody(std::unique_ptr<btCollisionShape> shape, BodyKind kind, double mass,
                                  const btTransform& pose, const ice::Material* iceMaterial) {
  if (!shape) throw ParameterError("createBody: no collision shape");
  btVector3 inertia(0, 0, 0);
  double m = 0.0;
  if (kind == BodyKind::Dynamic) {
    requirePositive("body mass", mass);
    m = mass;
    shape->calculateLocalInertia(m, inertia);
  }
  btRigidBody::btRigidBodyConstructionInfo info(m, nullptr, shape.get(), inertia);
  info.m_startWorldTransform = pose;
  auto body = std::make_unique<btRigidBody>(info);
  if (kind == BodyKind::Kinematic) {
    // mass 0 made it static; a kinematic body is moved by its owner and has a velocity
    body->setCollisionFlags((body->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
                            btCollisionObject::CF_KINEMATIC_OBJECT);
    body->setActivationState(DISABLE_DEACTIVATION);
  } else if (kind == BodyKind::Dynamic) {
    body->setActivationState(DISABLE_DEACTIVATION);  // ice pushes it; Bullet must not put it to sleep
  }
  btRigidBody& ref = *body;
  addRigidBody(body.get());
  m_ownedShapes.push_back(std::move(shape));
  m_ownedBodies.push_back(std::move(body));
  if (iceMaterial) registerIceContact(ref, *iceMaterial);
  return ref;
}

int IceWorld::registerIceContact(btRigidBody& body, const ice::Material& material) {
  material.validate();
  if (iceBodyIndex(body) >= 0) throw ParameterError("body is already registered for ice contact");
  auto b = std::make_unique<IceBody>();
  b->body = &body;
  b->material = material;
  std::vector<std::pair<const btCollisionShape*, btTransform>> leaves;
  btTransform identity;
  identity.setIdentity();
  flattenShape(body.getCollisionShape(), identity, leaves);
  for (auto& [shape, local] : leaves) {
    if (!shape->isConvex() && shape->getShapeType() != STATIC_PLANE_PROXYTYPE)
      throw ParameterError(std::string("ice contact: unsupported Bullet shape '") + shape->getName() +
                           "': use convex shapes, compounds of them, or static planes");
    b->leaves.push_back({shape, local});
  }
  m_iceBodies.push_back(std::move(b));
  return int(m_iceBodies.size() - 1);
}

void IceWorld::markExternallyIntegrated(btRigidBody& body) {
  if (!body.isKinematicObject())
    throw ParameterError("an externally integrated body must be kinematic for Bullet (BodyKind::Kinematic)");
  m_external.push_back(&body);
}

int IceWorld::iceBodyIndex(const btRigidBody& body) const {
  for (std::size_t k = 0; k < m_iceBodies.size(); ++k)
    if (m_iceBodies[k]->body == &body) return int(k);
  return -1;
}

Wrench IceWorld::iceWrench(const btRigidBody& body) const {
  const int k = iceBodyIndex(body);
  return k >= 0 ? m_iceBodies[k]->wrench : Wrench{};
}

std::size_t IceWorld::iceContactCount(const btRigidBody& body) const {
  const int k = iceBodyIndex(body);
  return k >= 0 ? m_iceBodies[k]->contacts : 0;
}

StepParticipant& IceWorld::addParticipant(std::unique_ptr<StepParticipant> participant) {
  if (!participant) throw ParameterError("addParticipant: null participant");
  m_participants.push_back(std::move(participant));
  return *m_participants.back();
}

void IceWorld::contactOneBody(IceBody& b, double dt) {
  auto& store = m_particles.store();
  const btTransform& bodyPose = b.body->getWorldTransform();
  const Eigen::Vector3d com = toEigen(bodyPose.getOrigin());
  const Eigen::Vector3d bodyV = toEigen(b.body->getLinearVelocity());
  const Eigen::Vector3d bodyW = toEigen(b.body->getAngularVelocity());
  const double reach = m_particles.maxRadius() + 0.5 * m_particles.neighbors().skin();
  if (b.pair.size() != m_particles.materialCount()) {
    b.pair.resize(m_particles.materialCount());
    for (std::size_t m = 0; m < b.pair.size(); ++m) {
      const ice::Material& pm = m_particles.material(std::uint16_t(m));
      b.pair[m] = ice::combineMaterials(pm, b.material, m_particles.config().restitutionModel,
                                        0.5 * (pm.restitution + b.material.restitution),
                                        0.5 * (pm.friction + b.material.friction));
    }
  }
  if (b.firstContact.size() < store.size()) {
    b.firstContact.resize(store.size(), IceBody::ContactRef{});  // appended particles have no history yet
  } else if (b.firstContact.size() > store.size()) {
    b.replaceHistory({}, store.size());  // removed outside removeParticles: start afresh
  }
  b.prepared.resize(b.leaves.size());
  for (std::size_t leafIndex = 0; leafIndex < b.leaves.size(); ++leafIndex) {
    const IceBody::Leaf& leaf = b.leaves[leafIndex];
    IceBody::PreparedLeaf& p = b.prepared[leafIndex];
    p.shape = prepareShape(*leaf.shape, bodyPose * leaf.local);
    if (p.shape.kind == PreparedShape::Kind::Plane) continue;  // a plane tests distance alone: no box
    btVector3 aabbMin, aabbMax;
    leaf.shape->getAabb(p.shape.pose, aabbMin, aabbMax);
    p.boxLo = toEigen(aabbMin);
    p.boxHi = toEigen(aabbMax);
  }
  const long n = long(store.size());
  int teamSize = 1;
  // the same team condition and static share as ParticleSystem::integrate
#pragma omp parallel if (n > 1024)
  {
#ifdef ICEBOND_HAVE_OPENMP
    const int self = omp_get_thread_num(), team = omp_get_num_threads();
#else
    const int self = 0, team = 1;
#endif
#pragma omp single
    {
      teamSize = team;
      if (b.parts.size() < std::size_t(team)) b.parts.resize(std::size_t(team));
    }  // (implied barrier)
    const ice::ThreadShare share = ice::staticShare(n, self, team);
    IceBody::ThreadPart& part = b.parts[std::size_t(self)];
    Wrench wrench;
    std::size_t contacts = 0;
    const bool firstStep = m_stepCount == 0;
    double startOverlap = 0.0;  // this thread's largest overlap / radius at the first step
    // Touching candidates go into a batch for the vectorised law (ice/surface_contact_batch.h); the
    // loads are summed from it lane by lane, in candidate order, and through plain doubles: adding a
    // law's result kept in Eigen's 3-vectors to force[i] and torque[i] stalled on store forwarding
    // (two 8-byte stores read back as one 16-byte load), ~40 % of the scalar contact's samples.
    ice::SurfaceContactBatch batch;
    batch.tangentialLaw = ice::tangentialLawOf(m_particles.config().restitutionModel);
    double* __restrict forces = reinterpret_cast<double*>(store.force.data());
    double* __restrict torques = reinterpret_cast<double*>(store.torque.data());
    auto flush = [&] {
      ice::evaluateSurfaceContactBatch(batch, dt);
      for (int l = 0; l < batch.count; ++l) {
        const std::uint32_t i = batch.particle[l];
        const double fx = batch.fx[l], fy = batch.fy[l], fz = batch.fz[l];
        const double ax = batch.armx[l], ay = batch.army[l], az = batch.armz[l];
        const double lx = batch.leverx[l], ly = batch.levery[l], lz = batch.leverz[l];
        double* f = forces + 3 * std::size_t(i);
        double* t = torques + 3 * std::size_t(i);
        f[0] += fx;
        f[1] += fy;
        f[2] += fz;
        t[0] += ay * fz - az * fy;  // arm x F
        t[1] += az * fx - ax * fz;
        t[2] += ax * fy - ay * fx;
        wrench.force -= Eigen::Vector3d(fx, fy, fz);
        wrench.torqueAboutCom += Eigen::Vector3d(lx, ly, lz).cross(-Eigen::Vector3d(fx, fy, fz));
        part.current.particle.push_back(i);
        part.current.leaf.push_back(batch.leaf[l]);
        part.current.spring.emplace_back(batch.sx[l], batch.sy[l], batch.sz[l]);
      }
      batch.count = 0;
    };
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(reach);  // a box grown by it holds every touching centre
    for (std::uint32_t leafIndex = 0; leafIndex < b.leaves.size(); ++leafIndex) {
      const IceBody::PreparedLeaf& leaf = b.prepared[leafIndex];
      // the contact of particle i, given its overlap and the unit normal from the shape to its centre:
      // the geometry and relative velocity here, the law and the loads in the batch
      auto touch = [&](std::uint32_t i, double overlap, const Eigen::Vector3d& normal) {
        const Eigen::Vector3d& centre = store.position[i];
        const double radius = store.radius[i];
        if (firstStep) startOverlap = std::max(startOverlap, overlap / radius);
        const Eigen::Vector3d spring = b.previousSpring(i, leafIndex);
        const Eigen::Vector3d arm = -(radius - 0.5 * overlap) * normal;  // centre -> contact
        const Eigen::Vector3d point = centre + arm;
        const Eigen::Vector3d lever = point - com;
        const Eigen::Vector3d vRel =
            (store.velocity[i] + store.angularVelocity[i].cross(arm)) - (bodyV + bodyW.cross(lever));
        const int l = batch.count++;
        batch.particle[l] = i;
        batch.leaf[l] = leafIndex;
        batch.setLaw(l, overlap, radius, store.mass[i], normal, vRel, spring, b.pair[store.material[i]]);
        batch.armx[l] = arm.x(); batch.army[l] = arm.y(); batch.armz[l] = arm.z();
        batch.leverx[l] = lever.x(); batch.levery[l] = lever.y(); batch.leverz[l] = lever.z();
        ++contacts;
        if (batch.count == ice::kSurfaceContactBatchSize) flush();
      };
      if (leaf.shape.kind == PreparedShape::Kind::Plane) {
        // floors and sea beds, the commonest leaf: the distance itself is the test (the same
        // operations as sphereVsShape's, so the same bits), run over this thread's own particles in
        // index order. Walking the grid cells near the plane instead made each thread visit every
        // candidate of the team and drop the others' (the granular bed's floor per 1000 steps: 0.30
        // -> 0.27 s on one thread, 0.170 -> 0.142 s on two). Only the order of the contacts changes,
        // so each particle's load is the same; the body's wrench sums them in another order.
        const double* __restrict radii = store.radius.data();
        for (long i = share.begin; i < share.end; ++i) {
          const double overlap = radii[i] - planeSignedDistance(store.position[std::size_t(i)], leaf.shape);
          if (overlap > 0.0) touch(std::uint32_t(i), overlap, leaf.shape.planeNormal);
        }
        continue;
      }
      // other shapes: candidates in grid-cell order (a deterministic order that needs no sort); a
      // particle is a candidate of a leaf at most once
      m_particles.neighbors().forEachParticleNear(leaf.boxLo - pad, leaf.boxHi + pad, [&](std::uint32_t i) {
        if (long(i) < share.begin || long(i) >= share.end) return;  // another thread's particle
        // the grid cells are coarse: most candidates miss the shape's bounding box by more than a radius
        const Eigen::Vector3d& centre = store.position[i];
        const double radius = store.radius[i];
        if (((centre.array() + radius) < leaf.boxLo.array()).any() ||
            ((centre.array() - radius) > leaf.boxHi.array()).any())
          return;
        if (certainlyApart(centre, radius, leaf.shape)) return;
        const SphereContact sc = sphereVsShape(centre, radius, leaf.shape);
        if (sc.touching) touch(i, sc.overlap, sc.normal);
      });
    }
    if (batch.count > 0) flush();
    part.wrench = wrench;
    part.contacts = contacts;
    if (firstStep && startOverlap > 0.0) {
#pragma omp critical(icebond_start_overlap)
      noteStartOverlap(startOverlap, "a body");
    }
    // every thread has read the previous step's history: forget it (every list, also those of
    // threads beyond this team), then index this step's, each thread its own particles
#pragma omp barrier
    for (std::size_t l = std::size_t(self); l < b.parts.size(); l += std::size_t(team)) {
      for (std::uint32_t p : b.parts[l].previous.particle) b.firstContact[p] = IceBody::ContactRef{};
      b.parts[l].previous.clear();
    }
#pragma omp barrier
    std::swap(part.previous, part.current);
    b.indexList(std::size_t(self));
  }
  // the body's wrench: the threads' partial sums in thread order, deterministic for a thread count
  b.wrench = Wrench{};
  b.contacts = 0;
  for (int t = 0; t < teamSize; ++t) {
    b.wrench.force += b.parts[std::size_t(t)].wrench.force;
    b.wrench.torqueAboutCom += b.parts[std::size_t(t)].wrench.torqueAboutCom;
    b.contacts += b.parts[std::size_t(t)].contacts;
  }
}

void IceWorld::computeBodyContacts(double dt) {
  if (m_particles.store().size() == 0) return;
  for (auto& b : m_iceBodies) contactOneBody(*b, dt);
}

void IceWorld::step() {
  using clock = std::chrono::steady_clock;
  const double dt = m_config.timeStep;
  auto mark = clock::now();
  auto lap = [&](int phase) {
    const auto now = clock::now();
    m_timings.seconds[phase] += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  // phases 1-2: participants read kinematics
  for (auto& p : m_participants) p->beginStep(*this, dt);
  lap(PhaseTimings::Participants);
  // phases 3-6: neighbours, bonds, ice–ice contact, gravity and water (overwrites particle forces)
  m_particles.computeForces(dt);
  lap(PhaseTimings::Particles);
  // phase 5: ice against Bullet bodies
  computeBodyContacts(dt);
  lap(PhaseTimings::Bodies);
  if (m_stepCount == 0) checkStartOverlaps();
  // phase 7: hull loads
  for (auto& p : m_participants) p->computeLoads(*this, dt);
  lap(PhaseTimings::Participants);
  // phase 8: integrate particles, participants, then Bullet's own bodies
  m_particles.integrate(dt);
  lap(PhaseTimings::Integrate);
  for (auto& p : m_participants) p->integrate(*this, dt);
  lap(PhaseTimings::Participants);
  // kinematic bodies (Bullet keeps some of them out of its non-static list): velocity from the move
  for (int k = 0; k < m_collisionObjects.size(); ++k) {
    btRigidBody* body = btRigidBody::upcast(m_collisionObjects[k]);
    if (body && body->isKinematicObject() &&
        std::find(m_external.begin(), m_external.end(), body) == m_external.end())
      body->saveKinematicState(dt);
  }
  for (int k = 0; k < m_nonStaticRigidBodies.size(); ++k) {
    btRigidBody* body = m_nonStaticRigidBodies[k];
    if (body->isStaticOrKinematicObject()) continue;
    // the world applies and clears external forces in every internal step (DESIGN.md section 1)
    body->clearForces();
    body->applyGravity();
    const int index = iceBodyIndex(*body);
    if (index >= 0) {
      body->applyCentralForce(toBullet(m_iceBodies[index]->wrench.force));
      body->applyTorque(toBullet(m_iceBodies[index]->wrench.torqueAboutCom));
    }
  }
  btDiscreteDynamicsWorld::internalSingleStepSimulation(dt);
  synchronizeMotionStates();
  clearForces();
  lap(PhaseTimings::Bullet);
  m_time += dt;
  ++m_stepCount;
  // phase 9: commit
  m_particles.commit(m_time);
  for (auto& p : m_participants) p->commit(*this, dt);
  lap(PhaseTimings::Commit);
  if (m_config.finiteCheckInterval > 0 && m_stepCount % std::uint64_t(m_config.finiteCheckInterval) == 0)
    m_particles.checkFinite(m_time);
}

// Once, at the first step: the particle pairs of the neighbour list (bonded pairs, at their rest length,
// are not in it) and the body contacts noted by computeBodyContacts. A warning, not an error: a user may
// mean it (a pre-stressed packing), but 0.3 m of overlap gave 115 MN at the first step without a word.
void IceWorld::checkStartOverlaps() {
  const auto& store = m_particles.store();
  const auto& list = m_particles.neighbors();
  const auto& first = list.pairFirst();
  const auto& partner = list.partner();
  for (std::size_t k = 0; k < partner.size(); ++k) {
    const std::uint32_t i = first[k], j = partner[k];
    const double d = m_config.particles.periodic.minimumImage(store.position[i] - store.position[j]).norm();
    const double overlap = store.radius[i] + store.radius[j] - d;
    if (overlap > 0) noteStartOverlap(overlap / std::min(store.radius[i], store.radius[j]), "another particle");
  }
  if (m_startOverlap > kStartOverlapWarning)
    std::cerr << "icebond: warning: at the first step a particle overlaps " << m_startOverlapWith << " by "
              << m_startOverlap << " of its radius (more than " << kStartOverlapWarning
              << "): its contact starts with a large force; place the ice clear of the bodies and of itself "
                 "(docs/api.md, \"What a C++ author trips on\")\n";
}

int IceWorld::stepSimulation(btScalar timeStep, int, btScalar) {
  m_stepRemainder += timeStep;
  int steps = 0;
  while (m_stepRemainder >= m_config.timeStep * (1.0 - 1e-9)) {
    step();
    m_stepRemainder -= m_config.timeStep;
    ++steps;
  }
  return steps;
}

void IceWorld::setTimeStep(double dt) {
  if (m_stepCount != 0) throw std::logic_error("IceWorld::setTimeStep: the world has already stepped");
  requireRange("dt", dt, 0.0, false, 10.0, true);
  m_config.timeStep = dt;
}

void IceWorld::remapContactHistory(const ice::IndexMap& oldToNew, std::size_t newCount) {
  for (auto& b : m_iceBodies) {
    IceBody::ContactList kept;
    b->forEachPrevious([&](std::uint32_t p, std::uint32_t leaf, const Eigen::Vector3d& spring) {
      if (p >= oldToNew.size() || oldToNew[p] == ice::kIndexRemoved) return;
      kept.particle.push_back(oldToNew[p]);
      kept.leaf.push_back(leaf);
      kept.spring.push_back(spring);
    });
    b->replaceHistory(std::move(kept), newCount);
  }
}

namespace {
void writeTransform(StateWriter& out, const btTransform& t) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.write(double(t.getBasis()[r][c]));
  for (int c = 0; c < 3; ++c) out.write(double(t.getOrigin()[c]));
}
btTransform readTransform(StateReader& in) {
  btMatrix3x3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[r][c] = in.read<double>();
  btVector3 o;
  for (int c = 0; c < 3; ++c) o[c] = in.read<double>();
  return btTransform(m, o);
}
void writeVector3(StateWriter& out, const btVector3& v) {
  for (int c = 0; c < 3; ++c) out.write(double(v[c]));
}
btVector3 readVector3(StateReader& in) {
  btVector3 v;
  for (int c = 0; c < 3; ++c) v[c] = in.read<double>();
  return v;
}
}  // namespace

void IceWorld::saveState(StateWriter& out) const {
  out.tag("ice-world");
  out.write(m_time);
  out.write(m_stepCount);
  out.write(m_stepRemainder);
  out.write(std::uint64_t(m_collisionObjects.size()));
  for (int k = 0; k < m_collisionObjects.size(); ++k) {
    const btRigidBody* body = btRigidBody::upcast(m_collisionObjects[k]);
    out.write(std::uint8_t(body != nullptr));
    if (!body) continue;
    writeTransform(out, body->getWorldTransform());
    writeTransform(out, body->getInterpolationWorldTransform());
    writeVector3(out, body->getLinearVelocity());
    writeVector3(out, body->getAngularVelocity());
    writeVector3(out, body->getInterpolationLinearVelocity());
    writeVector3(out, body->getInterpolationAngularVelocity());
  }
  out.write(std::uint64_t(m_iceBodies.size()));
  for (const auto& b : m_iceBodies) {
    out.write(b->wrench.force);
    out.write(b->wrench.torqueAboutCom);
    out.write(std::uint64_t(b->contacts));
    // one list, as if one thread had run: the threads' lists concatenated, indices made global
    IceBody::ContactList all;
    b->forEachPrevious([&](std::uint32_t p, std::uint32_t leaf, const Eigen::Vector3d& spring) {
      all.particle.push_back(p);
      all.leaf.push_back(leaf);
      all.spring.push_back(spring);
    });
    std::vector<std::int32_t> offset(b->parts.size(), 0), first(b->firstContact.size(), -1);
    for (std::size_t l = 1; l < b->parts.size(); ++l)
      offset[l] = offset[l - 1] + std::int32_t(b->parts[l - 1].previous.particle.size());
    for (std::size_t l = 0; l < b->parts.size(); ++l)
      for (std::int32_t next : b->parts[l].previous.next) all.next.push_back(next < 0 ? -1 : offset[l] + next);
    for (std::size_t p = 0; p < first.size(); ++p)
      if (b->firstContact[p].list >= 0)
        first[p] = offset[std::size_t(b->firstContact[p].list)] + b->firstContact[p].index;
    out.writeVector(all.particle);
    out.writeVector(all.leaf);
    out.writeVector(all.spring);
    out.writeVector(all.next);
    out.writeVector(first);
  }
  m_particles.saveState(out);
  out.write(std::uint64_t(m_participants.size()));
  for (const auto& p : m_participants) {
    out.tag(p->name().substr(0, 60).c_str());
    p->saveState(out);
  }
}

void IceWorld::loadState(StateReader& in) {
  in.expectTag("ice-world");
  in.read(m_time);
  in.read(m_stepCount);
  in.read(m_stepRemainder);
  in.expectCount("Bullet collision objects", std::uint64_t(m_collisionObjects.size()));
  for (int k = 0; k < m_collisionObjects.size(); ++k) {
    btRigidBody* body = btRigidBody::upcast(m_collisionObjects[k]);
    const bool saved = in.read<std::uint8_t>() != 0;
    if (saved != (body != nullptr)) throw CheckpointError("checkpoint does not match the scene: Bullet bodies differ");
    if (!body) continue;
    body->setWorldTransform(readTransform(in));
    body->setInterpolationWorldTransform(readTransform(in));
    body->setLinearVelocity(readVector3(in));
    body->setAngularVelocity(readVector3(in));
    body->setInterpolationLinearVelocity(readVector3(in));
    body->setInterpolationAngularVelocity(readVector3(in));
    if (body->getMotionState()) body->getMotionState()->setWorldTransform(body->getWorldTransform());
  }
  in.expectCount("ice-contact bodies", m_iceBodies.size());
  for (auto& b : m_iceBodies) {
    in.read(b->wrench.force);
    in.read(b->wrench.torqueAboutCom);
    b->contacts = std::size_t(in.read<std::uint64_t>());
    IceBody::ContactList saved;
    std::vector<std::int32_t> first;
    in.readVector(saved.particle);
    in.readVector(saved.leaf);
    in.readVector(saved.spring);
    in.readVector(saved.next);
    in.readVector(first);
    const std::size_t nc = saved.particle.size();
    bool ok = saved.leaf.size() == nc && saved.spring.size() == nc && saved.next.size() == nc;
    for (std::size_t k = 0; ok && k < nc; ++k)
      ok = saved.particle[k] < first.size() && saved.leaf[k] < b->leaves.size() && saved.next[k] < std::int32_t(nc);
    for (std::int32_t f : first) ok = ok && f < std::int32_t(nc);
    if (!ok) throw CheckpointError("checkpoint is corrupt: the ice–body contact history is inconsistent");
    // the chains are rebuilt from the contacts (a particle's contacts, one per leaf, in any order)
    saved.next.clear();
    b->replaceHistory(std::move(saved), first.size());
  }
  m_particles.loadState(in);
  in.expectCount("step participants", m_participants.size());
  for (auto& p : m_participants) {
    in.expectTag(p->name().substr(0, 60).c_str());
    p->loadState(in);
  }
}

}  // namespace icebond::btx
