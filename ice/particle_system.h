#pragma once
// The ice particle system: particles, materials, neighbour list, contact history, and the
// per-step force and integration loops for ice–ice contact, gravity and water (DESIGN.md section 3,
// phases 3, 5 (ice–ice), 6 and 8). Bodies and bonds add their forces between computeForces()
// and integrate(). Eigen only; no Bullet here.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "ice/chunked_force_sum.h"
#include "ice/hertz_mindlin.h"
#include "ice/material.h"
#include "ice/neighbor_list.h"
#include "ice/pair_exclusions.h"
#include "ice/particle_interaction.h"
#include "ice/particle_store.h"
#include "ice/periodic_box.h"
#include "ice/water.h"

namespace icebond::ice {

struct ParticleSystemConfig {
  Eigen::Vector3d gravity{0.0, 0.0, -9.80665};  // [m/s^2]
  WaterConfig water;
  PeriodicBox periodic;
  double skin = -1.0;  // Verlet skin [m]; < 0 picks 0.1 * the mean particle radius
  RestitutionModel restitutionModel = RestitutionModel::ExactHertz;
  double speedLimit = 1000.0;  // [m/s] no ice particle moves this fast: above it the run has blown up

  void validate() const;
};

// Advice on the time step from the particle set (Rayleigh wave step and Hertz contact step).
struct TimeStepAdvice {
  double rayleighStep = 0.0;        // pi R sqrt(rho/G) / (0.1631 nu + 0.8766), smallest particle [s]
  double contactDuration = 0.0;     // Hertz contact duration at the reference speed [s]
  double referenceSpeed = 0.0;      // [m/s]
  double recommendedStep = 0.0;     // min(0.2 rayleighStep, contactDuration / 20) [s]
};

class ParticleSystem {
 public:
  explicit ParticleSystem(ParticleSystemConfig config = {});

  ParticleStore& store() { return m_store; }
  const ParticleStore& store() const { return m_store; }
  PairExclusions& exclusions() { return m_exclusions; }
  const ParticleSystemConfig& config() const { return m_config; }
  ParticleSystemConfig& mutableConfig() { return m_config; }

  // Materials: index 0 exists (default ice) until replaced.
  std::uint16_t addMaterial(const Material& m);
  void setMaterial(std::uint16_t index, const Material& m);
  const Material& material(std::uint16_t index) const { return m_materials.at(index); }
  std::size_t materialCount() const { return m_materials.size(); }
  const HertzPairMaterial& pairMaterial(std::uint16_t a, std::uint16_t b) const {
    return m_pairMaterials[std::size_t(a) * m_materials.size() + b];
  }

  std::size_t addParticle(const Eigen::Vector3d& centre, double radius, std::uint16_t materialIndex = 0);

  // Phase 3, 5 (ice–ice) and 6: rebuilds neighbours when needed, then fills force/torque with
  // contact, gravity and water loads. Overwrites force/torque (this is the step's zeroing).
  void computeForces(double dt);
  // Extra particle–particle models (bonds); called in the order added.
  void addInteraction(std::shared_ptr<ParticleInteraction> interaction);
  // Phase 9: lets every interaction carry out what the step flagged.
  void commit(double time);
  // Forces a neighbour-list rebuild at the next computeForces().
  void requestNeighborRebuild() { m_forceRebuild = true; }
  // Hands the excluded pair (i, j) back to contact (a bond broke): the exclusion goes, and the pair
  // joins the current neighbour list at flushReleasedPairs() instead of costing a rebuild (in a
  // breaking sheet, breaks came every few dozen steps and each rebuild cost about two steps).
  void releasePair(std::uint32_t i, std::uint32_t j);
  // Inserts the released pairs into the neighbour list (no-op when none are pending, or when a
  // rebuild is due anyway). BondSystem calls it after its breaks; computeForces() also does.
  void flushReleasedPairs();

  // Removes the particles with remove[i] != 0 (between steps: commit() is the place). The store is
  // compacted (survivors keep their order) and everything indexed by particle is renumbered through
  // one old -> new table: contact exclusions, the pair list and its contact history, every
  // interaction (remapParticles) and every listener. Returns the number removed.
  std::size_t removeParticles(const std::vector<std::uint8_t>& remove);
  // The neighbour list stays valid through a removal (no rebuild).
  // Called with the old -> new table after every removal (IceWorld's body-contact history).
  void addRemapListener(std::function<void(const IndexMap&, std::size_t)> listener) {
    m_remapListeners.push_back(std::move(listener));
  }

  // Checkpoint: particles, neighbour list, contact history, exclusions and every interaction, in
  // the order added. Materials and configuration are rebuilt by the scene, not stored.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

  // Phase 8: symplectic Euler on translation and rotation; wraps periodic positions.
  void integrate(double dt);

  // Diagnostics.
  double kineticEnergy() const;               // translational + rotational [J]
  // Symplectic Euler is leapfrog with the stored velocities at half steps (t - dt/2 after
  // integrate()). After computeForces() at time t, the kinetic energy at t is that of
  // v + (dt/2) F/m (and likewise for spin): the energy diagnostic that matches the scheme [J].
  double synchronizedKineticEnergy(double dt) const;
  // Hertz normal + tangential spring energy of the listed pairs at the current positions, with the
  // springs of the last computeForces() (so: call it between computeForces() and integrate()) [J].
  double contactElasticEnergy() const;
  double gravitationalPotentialEnergy() const;  // -m g.x [J]
  std::size_t activeContactCount() const { return m_activeContacts; }
  const NeighborList& neighbors() const { return m_neighbors; }
  double maxRadius() const;  // [m]; cached once the system is prepared (set-up, not per step)
  TimeStepAdvice timeStepAdvice(double referenceSpeed) const;
  // FNV-1a hash of positions, velocities and angular velocities (bitwise).
  std::uint64_t stateHash() const;
  // Throws std::runtime_error naming the first particle with a non-finite state or a speed above
  // config().speedLimit (a blown-up run that is still finite).
  void checkFinite(double time) const;

 private:
  void prepare();  // pair-material table, skin, exclusions sizing
  void rebuildNeighbors();
  // carries each pair's tangential spring to its index in the changed list (previousPairIndex)
  void carryContactHistory();

  ParticleSystemConfig m_config;
  ParticleStore m_store;
  std::vector<Material> m_materials;
  std::vector<HertzPairMaterial> m_pairMaterials;  // (materials x materials)
  bool m_prepared = false;
  double m_maxRadius = 0.0;  // largest particle radius, set by prepare() [m]
  PairExclusions m_exclusions;
  NeighborList m_neighbors;
  // Gravity and water on every particle: overwrites force/torque (the step's zeroing).
  void bodyLoads();
  // Hertz–Mindlin over the pair-list rows [rowBegin, rowEnd), each pair evaluated once and its
  // force added to both particles: force[p - base] += ... (base: first index the buffer holds).
  // Returns the number of touching pairs.
  std::size_t contactRows(std::uint32_t rowBegin, std::uint32_t rowEnd, Eigen::Vector3d* force,
                          Eigen::Vector3d* torque, std::uint32_t base, double dt);
  // per pair (neighbour-list order)
  std::vector<Eigen::Vector3d> m_pairSpring;   // tangential spring [m]
  std::vector<Eigen::Vector3d> m_springScratch;
  ChunkedForceSum m_chunks;  // several threads: row chunks and their partial sums
  std::uint64_t m_chunksForBuild = ~0ull;  // neighbour-list changeCount the chunks were cut for
  std::size_t m_activeContacts = 0;
  bool m_forceRebuild = false;
  std::vector<std::shared_ptr<ParticleInteraction>> m_interactions;
  std::vector<std::function<void(const IndexMap&, std::size_t)>> m_remapListeners;
  IndexMap m_indexMap;                    // scratch of removeParticles
  std::vector<std::uint32_t> m_pairMap;   // scratch: new pair -> old pair
  std::vector<std::pair<std::uint32_t, std::uint32_t>> m_released;  // pairs released since the last flush (i < j)
};

}  // namespace icebond::ice
