#pragma once
// BondSystem: the parallel bonds of a particle system as a ParticleInteraction (DESIGN.md sections
// 3 and 4). Each step (phase 4) it evaluates every intact bond, adds its loads to both particles
// (ChunkedForceSum: deterministic for a given thread count) and flags bonds whose stress test
// fails. In commit (phase 9) it breaks
// the flagged bonds for good, records a break event, and removes the pair from the contact
// exclusions, so the next neighbour build hands the pair to Hertz–Mindlin contact.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "ice/bond_batch.h"
#include "ice/bond_failure.h"
#include "ice/bond_store.h"
#include "ice/chunked_force_sum.h"
#include "ice/particle_interaction.h"

namespace icebond::ice {

class ParticleSystem;

// One broken bond.
struct BondBreakEvent {
  double time = 0.0;                                 // end of the step it broke in [s]
  std::uint64_t first = 0, second = 0;               // particle ids (ParticleStore::id; = index if none removed) [-]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // bond centre [m]
  BondFailureMode mode = BondFailureMode::None;      // tension or shear
  std::uint8_t unused[7] = {};                       // the padding after mode, zeroed: checkpoints are byte-deterministic
  double sigma = 0.0;                                // normal stress measure at break [Pa]
  double tau = 0.0;                                  // shear stress measure at break [Pa]
};
static_assert(sizeof(BondBreakEvent) == 8 * 9, "BondBreakEvent has padding that a checkpoint would write unzeroed");

struct BondSystemConfig {
  // null: BeamStressCriterion(normalStress)
  std::shared_ptr<const BondFailureCriterion> criterion;
  NormalStressMeasure normalStress = NormalStressMeasure::TensionOnly;
  bool breakable = true;  // false: never flag (elastic lattice tests)
};

class BondSystem : public ParticleInteraction {
 public:
  explicit BondSystem(BondSystemConfig config = {});

  BondStore& bonds() { return m_bonds; }
  const BondStore& bonds() const { return m_bonds; }
  const BondFailureCriterion& criterion() const { return *m_criterion; }
  std::uint16_t addType(const BondType& t) { return m_bonds.addType(t); }

  // Bonds particles i and j of the system with their current distance as rest length, and excludes
  // the pair from contact. Returns the bond index.
  std::size_t addBond(ParticleSystem& system, std::uint32_t i, std::uint32_t j, std::uint16_t type);

  // ParticleInteraction
  void addForces(ParticleSystem& system, double dt) override;
  void commit(ParticleSystem& system, double time) override;
  // Bonds of removed particles go (intact ones are counted in removedCount(), not as broken); rows of
  // broken bonds are dropped too, so the store stays bounded in a fed run.
  void remapParticles(const IndexMap& oldToNew, std::size_t newCount) override;
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

  // The stress test on bond b's stored state: sigma, tau and mode as the last evaluation found them
  // (the same operations; a broken bond keeps the state it broke with).
  BondAssessment assessment(std::size_t b) const;
  // Breaks bond b at once (scripted cuts); the event gets mode None.
  void breakBond(ParticleSystem& system, std::size_t b, double time);

  std::size_t intactCount() const { return m_active.size(); }
  std::size_t brokenCount() const { return m_brokenCount; }
  std::size_t removedCount() const { return m_removedCount; }  // intact bonds dropped with their particles
  const std::vector<BondBreakEvent>& events() const { return m_events; }
  // Intact bonds per particle, as doubles (for VTK scalars).
  void intactBondsPerParticle(std::size_t particleCount, std::vector<double>& out) const;
  // The piece (connected component over intact bonds) of each particle, named by the smallest stable
  // id (ParticleStore::id) in it, as doubles for VTK (exact below 2^53): each floe gets one colour, and
  // a piece keeps its name from snapshot to snapshot while that particle lives.
  void pieceIds(const std::vector<std::uint64_t>& ids, std::vector<double>& out) const;
  // Bond evaluations so far (benchmarks).
  std::uint64_t bondUpdates() const { return m_updates; }
  // The old rule of thumb for the step: 0.4 min_i sqrt(m_i / sum k) over translation (kn A + ks A per
  // bond) and rotation (kn I + ks J + ks A R^2 per bond) [s]; infinity without bonds. 2.36e-5 s for
  // D = 0.76 m, E = 4 GPa, where the lattice's real limit is 1.43e-4 s (9.2e-5 s with bond damping 0.1):
  // see ice/lattice_stability.h for the limit and the default step.
  double advisedTimeStep(const ParticleSystem& system) const;
  // Elastic energy stored in intact bonds [J].
  double elasticEnergy(const ParticleSystem& system) const;

 private:
  // Bonds m_active[activeBegin, activeEnd): state, flags, and loads added to force/torque[p - base].
  // Returns the number of bonds flagged.
  std::size_t evaluateBonds(ParticleSystem& system, std::uint32_t activeBegin, std::uint32_t activeEnd,
                            Eigen::Vector3d* force, Eigen::Vector3d* torque, std::uint32_t base, double dt);
  // Breaks bond b and records the event: its mode is the stress test's if the bond failed it (flagged),
  // else None (a scripted cut); sigma and tau are those of its state.
  void recordBreak(ParticleSystem& system, std::uint32_t b, double time, bool failed);
  // What the stress test measures on bond b, with |Fs| and |Mb| given (the batch has them already).
  BondLoadMeasure loadMeasure(std::size_t b, double shearMagnitude, double bendMagnitude) const;
  // m_laneConstants for the store's constants rows (rebuilt when rows were added or loaded)
  void refreshLaneConstants();

  BondSystemConfig m_config;
  std::shared_ptr<const BondFailureCriterion> m_criterion;
  const BeamStressCriterion* m_beam = nullptr;  // m_criterion when it is the default (inlined)
  BondStore m_bonds;
  std::vector<std::uint32_t> m_active;  // intact bond indices, ascending
  ChunkedForceSum m_chunks;  // several threads: chunks of m_active and their partial sums
  bool m_chunksDirty = true;
  std::size_t m_flagged = 0;
  std::size_t m_brokenCount = 0;
  std::size_t m_removedCount = 0;
  std::vector<std::uint32_t> m_keep;  // scratch of remapParticles
  std::uint64_t m_updates = 0;
  std::vector<BondBreakEvent> m_events;
  // per constants row: what the batched law and its stress test read (ice/bond_batch.h)
  std::vector<BondLaneConstants> m_laneConstants;
  std::uint64_t m_laneConstantsVersion = ~std::uint64_t(0);  // BondStore::constantsVersion they were made for (~0: none)
};

}  // namespace icebond::ice
