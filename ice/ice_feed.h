#pragma once
// Ice feed: a bounded domain around the hull in which the intact sheet is semi-infinite
// (DESIGN.md section 7). Upstream, the sheet is pushed by its newest lattice columns, which move at
// the drift speed; whenever the upstream edge has advanced one column pitch D past the feed boundary,
// a new column, a copy of the edge column shifted by -D along x (the hcp sheet is invariant under that
// shift), is inserted and bonded to the edge at rest length, so the seam is not a crack. The oldest
// driven column is then released. With a `beyond` sheet (feed-push = sheet), the driven columns stand
// for the end of the semi-infinite floating sheet upstream of the boundary instead of a clamp: each
// lattice row's section keeps only its mean x velocity at the drift speed, and takes the end force and
// moment that a semi-infinite beam on a Winkler foundation exerts at that heave and slope (docs/ice_feed.md).
// Downstream (x beyond a set line) and, with free lateral edges,
// sideways, particles are removed, intact or broken; the removed mass is counted.
//
// Insertion and removal happen only in commit() (phase 9, after the bonds' breaks): the store
// compacts and everything indexed by particle is renumbered through ParticleSystem::removeParticles,
// so the step's loops never see holes and results stay repeatable for a given thread count.
#include <cstdint>
#include <memory>
#include <vector>

#include "ice/ice_sheet.h"
#include "ice/particle_interaction.h"
#include "ice/particle_store.h"

namespace icebond::ice {

class BondSystem;

struct IceFeedConfig {
  double speed = 0.5;               // drift speed along +x of the driven columns [m/s]
  double rampTime = 0.0;            // the drift speed rises smoothly from 0 to `speed` over this time [s]
  int drivenColumns = 2;            // newest columns moved at the drift speed [-]
  bool pushAlongXOnly = false;      // driven columns: only their x velocity held (else all of their motion)
  bool insert = true;               // false: no new ice (the sheet runs out), removal only
  double removeBeyondX = 1e300;     // particles with x above this are removed [m]
  double removeBeyondAbsY = 1e300;  // and, for free lateral edges, with |y| above this [m]
  double touchTolerance = 1e-6;     // relative: new pairs closer than D (1 + tol) are bonded [-]
  // the semi-infinite sheet beyond the boundary (on when foundationModulus > 0; excludes pushAlongXOnly)
  struct BeyondSheet {
    double foundationModulus = 0.0;     // k = rho_w g [N/m^3]
    double characteristicLength = 0.0;  // l = (D_flex / k)^(1/4) of the sheet [m]
    double rowWidth = 0.0;              // width of sheet each lattice row's section stands for [m]
  } beyond;
  bool beyondSheet() const { return beyond.foundationModulus > 0.0; }

  void validate() const;
};

class IceFeed final : public ParticleInteraction {
 public:
  IceFeed(IceFeedConfig config, std::shared_ptr<BondSystem> bonds);

  // Takes the sheet just built: its lowest drivenColumns lattice columns become the driven ones
  // (prescribed at the drift speed), the lowest is the edge the feed copies, and the feed boundary
  // is that column's smallest x.
  void attachSheet(ParticleSystem& system, const IceSheetInfo& sheet);

  // ParticleInteraction
  // (the beyond sheet's end loads and the sections' x drive; nothing otherwise)
  void addForces(ParticleSystem& system, double dt) override;
  void commit(ParticleSystem& system, double time) override;
  void remapParticles(const IndexMap& oldToNew, std::size_t newCount) override;
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

  // The whole sheet was moved by dx along x after attachSheet() (scene set-up): the boundary moves too.
  void shiftBoundary(double dx) { m_boundaryX += dx; }
  const IceFeedConfig& config() const { return m_config; }
  // The drift speed at `time`: speed x S(time / rampTime), S(s) = s^2 (3 - 2 s) on [0, 1] (velocity and
  // acceleration continuous, no acceleration at either end); `speed` from the start when rampTime = 0.
  double speedAt(double time) const;
  // Sets the driven columns' velocity along x (the ramp: the scene calls it before each of its steps;
  // a fed column copies the edge's velocity). With the beyond sheet, the sections' mean x velocity
  // reaches `speed` at the end of the next step.
  void drive(ParticleSystem& system, double speed);
  double boundaryX() const { return m_boundaryX; }                // [m]
  std::uint64_t fedParticles() const { return m_fedParticles; }
  std::uint64_t fedColumns() const { return m_fedColumns; }
  std::uint64_t removedParticles() const { return m_removedParticles; }
  double removedMass() const { return m_removedMass; }            // [kg]
  std::size_t columnSize() const { return m_driven.empty() ? 0 : m_driven.front().size(); }
  // The beyond sheet's end loads on section s (one per lattice row) at the last addForces, as they act on
  // the section's centroid: heave force [N] and moment about y [N m]; and the heave of the sheet's end from
  // its rest level [m] and its rotation about y [rad].
  struct SectionEnd {
    double force = 0.0, moment = 0.0, heave = 0.0, rotation = 0.0;
  };
  const std::vector<SectionEnd>& sectionEnds() const { return m_ends; }
  // The end stiffness of a semi-infinite beam on a Winkler foundation k with beta = 1 / (sqrt 2 l), per
  // unit width (Hetenyi 1946, the end load and moment inverted): [F; M] = -(k / beta)
  // [[1, 1/(2 beta)], [1/(2 beta), 1/(2 beta^2)]] [w; phi], w the end's heave, phi the slope dw/ds into the sheet.
  static void semiInfiniteEndLoads(double k, double l, double heave, double slope, double& force, double& moment);

 private:
  void insertColumn(ParticleSystem& system);
  std::uint8_t drivenFlags() const {
    if (m_config.beyondSheet()) return kParticleFeedEdge;  // the sections' loads and x drive come from addForces
    return std::uint8_t(kParticleFeedEdge | kParticlePrescribed | (m_config.pushAlongXOnly ? kParticlePrescribedXOnly : 0));
  }

  IceFeedConfig m_config;
  std::shared_ptr<BondSystem> m_bonds;
  std::uint16_t m_bondType = 0;
  double m_pitch = 0.0;      // D [m]
  double m_boundaryX = 0.0;  // new columns start at or just above this x [m]
  // driven columns, newest (the edge) first; particle indices (renumbered on removal)
  std::vector<std::vector<std::uint32_t>> m_driven;
  // with the beyond sheet: each driven particle's section (its lattice row), parallel to m_driven, the
  // sections' rest heave (mean z at attach), the drive speed, and per-section scratch
  std::vector<std::vector<std::uint32_t>> m_section;
  std::vector<double> m_restZ;
  double m_driveSpeed = 0.0;
  std::vector<SectionEnd> m_ends;
  struct SectionSums {
    double mass = 0.0, massZ = 0.0, momentumX = 0.0, forceX = 0.0, rotation = 0.0, count = 0.0;
  };
  std::vector<SectionSums> m_sums;  // scratch of addForces, per section
  std::uint64_t m_fedParticles = 0, m_fedColumns = 0, m_removedParticles = 0;
  double m_removedMass = 0.0;
  std::vector<std::uint8_t> m_remove;  // scratch: removal mask
};

}  // namespace icebond::ice
