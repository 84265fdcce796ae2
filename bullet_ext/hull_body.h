#pragma once
// The floating hull as seen by Bullet and by IceWorld (DESIGN.md sections 1, 3 and 4):
//  - collision: a btCompoundShape built from the axisymmetric (z, r) profile, one child per segment
//    (btCylinderShapeZ for cylinders; for cone frustums the exact ConeFrustumShape, or on request a
//    btConvexHullShape of two fine circles);
//  - dynamics: a kinematic btRigidBody marked externally integrated. Each internal step, in phase 7,
//    HullBody sums its HullLoads (hydrostatics, radiation, drag, mooring, constant forces) and the ice
//    contact wrench (moved to the reference point); in phase 8 it integrates the 6-DOF equation with
//    the full (M_rb + A_inf) 6x6 mass (hydro::HullDynamics, Eigen), advances the loads' own state,
//    and writes pose and velocity back to Bullet, whose body keeps serving ice contact queries.
// The Bullet body's origin is the hull reference point (0,0,0 at rest), its axes the hull axes.
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <memory>
#include <string>
#include <vector>

#include "bullet_ext/ice_world.h"
#include "bullet_ext/step_participant.h"
#include "hydro/hull_dynamics.h"
#include "hydro/hull_load.h"
#include "hydro/hull_profile.h"
#include "hydro/static_equilibrium.h"
#include "ice/material.h"

namespace icebond::btx {

struct HullBodyDef {
  hydro::HullProfile profile;                                   // hull frame (z, r) stations
  hydro::HullMassProperties mass;                               // about the reference point's frame
  hydro::Matrix6d addedMassInfinite = hydro::Matrix6d::Zero();  // A_inf, hull axes [SI]
  hydro::DofLocks locks;                                        // held DOFs
  hydro::Vector6d initialPosition = hydro::Vector6d::Zero();    // [m, rad] surge..yaw
  const ice::Material* iceMaterial = nullptr;                   // hull material for ice contact (null: none)
  int circleSegments = 0;  // cone frustums: 0 = exact ConeFrustumShape, else a convex hull of two N-gons
  // contact shape of a convex hull mesh (floater definitions with [geometry] mesh): when not empty, a
  // btConvexHullShape of these hull-frame points (collision margin 1 mm) replaces the profile's shapes
  std::vector<Eigen::Vector3d> convexHullPoints;
};

// Compound collision shape of the profile (hull frame); it owns its children.
class HullShape : public btCompoundShape {
 public:
  HullShape(const hydro::HullProfile& profile, int circleSegments);
  // One convex child: the convex hull of the points (hull frame).
  explicit HullShape(const std::vector<Eigen::Vector3d>& convexHullPoints);
  ~HullShape() override;
  HullShape(const HullShape&) = delete;
  HullShape& operator=(const HullShape&) = delete;

 private:
  std::vector<std::unique_ptr<btCollisionShape>> m_children;
};

class HullBody final : public StepParticipant {
 public:
  // Creates the Bullet body in `world`, registers this participant with it and returns it.
  static HullBody& create(IceWorld& world, HullBodyDef def);

  std::string name() const override { return "hull"; }
  void addLoad(std::unique_ptr<hydro::HullLoad> load);
  template <class T>
  T* findLoad() {
    for (auto& l : m_loads)
      if (auto* t = dynamic_cast<T*>(l.get())) return t;
    return nullptr;
  }

  btRigidBody& body() { return *m_body; }
  const btRigidBody& body() const { return *m_body; }
  const hydro::HullState& state() const { return m_dynamics.state(); }
  const hydro::HullDynamics& dynamics() const { return m_dynamics; }
  // Wrenches of the last step about the reference point, world axes [N, N m].
  const hydro::Vector6d& loadWrench() const { return m_loadWrench; }
  const hydro::Vector6d& iceWrench() const { return m_iceWrench; }
  // The loads' rest wrenches plus the weight with the hull held at rest at `position` [N, N m].
  hydro::Vector6d restWrench(const hydro::Vector6d& position) const;
  // The position at which the hull rests under the constant `applied` wrench (about the reference point,
  // world axes), from the current position (hydro/static_equilibrium.h).
  hydro::StaticEquilibrium staticEquilibrium(const hydro::Vector6d& applied,
                                             const hydro::StaticEquilibriumOptions& options = {}) const;
  // CSV columns of all loads (names with units) and their values.
  std::vector<std::string> loadColumns() const;
  void loadValues(std::vector<double>& out) const;

  void beginStep(IceWorld& world, double dt) override;
  void computeLoads(IceWorld& world, double dt) override;
  void integrate(IceWorld& world, double dt) override;
  // Checkpoint: the 6-DOF state, the step's wrenches and every load's own state (IceWorld restores
  // the Bullet body's pose and velocity itself).
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

 private:
  HullBody(IceWorld& world, HullBodyDef def);
  void writeToBullet();

  btRigidBody* m_body = nullptr;
  IceWorld* m_world = nullptr;
  hydro::HullDynamics m_dynamics;
  std::vector<std::unique_ptr<hydro::HullLoad>> m_loads;
  hydro::HullState m_start;                                // state at the start of the step
  hydro::Vector6d m_loadWrench = hydro::Vector6d::Zero();  // sum of HullLoads [N, N m]
  hydro::Vector6d m_iceWrench = hydro::Vector6d::Zero();   // ice, about the reference point [N, N m]
};

}  // namespace icebond::btx
