#pragma once
// IceWorld: a btDiscreteDynamicsWorld that also owns the ice particle system and the order of one
// internal step (DESIGN.md section 3). Ordinary Bullet rigid bodies (static, kinematic, dynamic)
// touch the particles through Hertz–Mindlin contact on their collision shapes; the reaction goes
// onto the body. Bodies integrated outside Bullet (the hull with its 6x6 added mass) are kinematic
// for Bullet and marked externally integrated.
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <Eigen/Core>
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bullet_ext/step_participant.h"
#include "ice/hertz_mindlin.h"
#include "ice/material.h"
#include "ice/particle_system.h"

class btCollisionShape;

namespace icebond::btx {

struct IceWorldConfig {
  double timeStep = 5e-5;                 // internal step dt [s]
  ice::ParticleSystemConfig particles;    // gravity, water, periodic box, skin
  int finiteCheckInterval = 100;          // steps between non-finite checks (0: never)
  void validate() const;
};

// Force and moment on a body from the ice in the current step.
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();         // [N]
  Eigen::Vector3d torqueAboutCom = Eigen::Vector3d::Zero();  // about the body's centre of mass [N m]
  // Moment of this wrench about a point p [N m].
  Eigen::Vector3d torqueAbout(const Eigen::Vector3d& p, const Eigen::Vector3d& com) const {
    return torqueAboutCom + (com - p).cross(force);
  }
};

enum class BodyKind { Static, Kinematic, Dynamic };

// Wall-clock time per step phase, accumulated [s]. Integrate is the particles' integration; the
// participants' own (hull, mooring) counts under Participants with their other phases.
struct PhaseTimings {
  enum Phase { Particles, Bodies, Participants, Integrate, Bullet, Commit, Count };
  std::array<double, Count> seconds{};
  static const char* name(int phase);
};

namespace detail {
// Bullet's collision configuration, dispatcher, broadphase and solver, constructed before the
// btDiscreteDynamicsWorld base that keeps raw pointers to them.
struct BulletCore {
  BulletCore();
  std::unique_ptr<btDefaultCollisionConfiguration> collisionConfiguration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
};
}  // namespace detail

// A particle overlapping a body or another particle by more than this fraction of its radius at the
// first step is warned about, once (IceWorld::step).
constexpr double kStartOverlapWarning = 0.1;

class IceWorld : private detail::BulletCore, public btDiscreteDynamicsWorld {
 public:
  explicit IceWorld(IceWorldConfig config = {});
  ~IceWorld() override;
  IceWorld(const IceWorld&) = delete;
  IceWorld& operator=(const IceWorld&) = delete;

  ice::ParticleSystem& particles() { return m_particles; }
  const ice::ParticleSystem& particles() const { return m_particles; }
  const IceWorldConfig& config() const { return m_config; }

  // Creates a body the world owns (shape included), adds it to Bullet and, when iceMaterial is
  // given, to ice contact. Mass is ignored for static/kinematic bodies.
  btRigidBody& createBody(std::unique_ptr<btCollisionShape> shape, BodyKind kind, double mass,
                          const btTransform& pose, const ice::Material* iceMaterial);
  // Keeps a shape alive as long as the world (children of compound shapes); returns it.
  template <class Shape>
  Shape& ownShape(std::unique_ptr<Shape> shape) {
    Shape& ref = *shape;
    m_ownedShapes.push_back(std::move(shape));
    return ref;
  }
  // Registers an existing body (already in this world) for ice contact; returns its ice index.
  int registerIceContact(btRigidBody& body, const ice::Material& material);
  // Bodies whose pose and velocity a participant sets (Bullet neither integrates them nor derives
  // their velocity from the pose change).
  void markExternallyIntegrated(btRigidBody& body);
  // Ice wrench of the current step on a registered body (zero if not registered).
  Wrench iceWrench(const btRigidBody& body) const;
  int iceBodyIndex(const btRigidBody& body) const;
  std::size_t iceBodyCount() const { return m_iceBodies.size(); }
  // Number of particles touching the body in the current step.
  std::size_t iceContactCount(const btRigidBody& body) const;

  StepParticipant& addParticipant(std::unique_ptr<StepParticipant> participant);
  template <class T>
  T* findParticipant() {
    for (auto& p : m_participants)
      if (auto* t = dynamic_cast<T*>(p.get())) return t;
    return nullptr;
  }

  // One internal step of config().timeStep, all phases.
  void step();
  // Bullet's entry point, redirected: advances whole internal steps covering timeStep.
  int stepSimulation(btScalar timeStep, int maxSubSteps = 1, btScalar fixedTimeStep = btScalar(1.) / btScalar(60.)) override;

  // Checkpoint: time and step counters, Bullet bodies' poses and velocities, the ice–body contact
  // history, the particle system (with its interactions) and every participant, in the order added.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

  // Sets the internal step before the first step (a scene that derives dt from what it built) [s].
  void setTimeStep(double dt);

  double time() const { return m_time; }
  std::uint64_t stepCount() const { return m_stepCount; }
  const PhaseTimings& timings() const { return m_timings; }

 private:
  struct IceBody;
  void computeBodyContacts(double dt);
  void contactOneBody(IceBody& body, double dt);
  void remapContactHistory(const ice::IndexMap& oldToNew, std::size_t newCount);

  IceWorldConfig m_config;
  ice::ParticleSystem m_particles;
  std::vector<std::unique_ptr<IceBody>> m_iceBodies;
  std::vector<std::unique_ptr<btCollisionShape>> m_ownedShapes;
  std::vector<std::unique_ptr<btRigidBody>> m_ownedBodies;
  std::vector<const btRigidBody*> m_external;
  std::vector<std::unique_ptr<StepParticipant>> m_participants;
  double m_time = 0.0;
  std::uint64_t m_stepCount = 0;
  double m_stepRemainder = 0.0;
  PhaseTimings m_timings;
  // the largest overlap / radius of a particle on a body or another particle at the first step: a
  // placement mistake (a sheet built into a shape) that the contact law turns into huge forces
  double m_startOverlap = 0.0;
  const char* m_startOverlapWith = "";
  void noteStartOverlap(double ratio, const char* with) {
    if (ratio > m_startOverlap) m_startOverlap = ratio, m_startOverlapWith = with;
  }
  void checkStartOverlaps();
};

}  // namespace icebond::btx
