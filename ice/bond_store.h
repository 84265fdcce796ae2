#pragma once
// Structure-of-arrays storage of parallel bonds (DESIGN.md section 4). Bonds are referred to by
// index; particles by particle index. Constant per-type data (modulus, strengths, damping) lives in
// a small table of BondType, and the constants each bond derives from its type and its particles
// (section, stiffness, damping: 96 B) in a table of distinct BondConstants that bonds share (one row
// for a sheet of equal spheres), so a bond row is its pair and its state: 111 B
// (docs/bonds.md, "Memory").
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "common/state_stream.h"
#include "ice/index_map.h"
#include "ice/parallel_bond.h"
#include "ice/vector3_column.h"

namespace icebond::ice {

// Material of a set of bonds; constant during a run.
struct BondType {
  double youngsModulus = 4.0e9;     // E of the bond material [Pa]
  double poissonRatio = 0.3;        // nu (G = E / (2 (1 + nu))) [-]
  double radiusMultiplier = 1.0;    // lambda, R = lambda min(Ri, Rj) [-]
  double tensileStrength = 0.49e6;  // sigma_c [Pa]
  double shearStrength = 0.49e6;    // tau_c [Pa]
  double dampingRatio = 0.0;        // zeta of the viscous bond damping (0: none) [-]

  // Throws ParameterError naming the field, its value and the allowed range.
  void validate() const;
};

// What a bond derives from its type and the radii, masses and moments of inertia of its particles.
struct BondConstants {
  BondSection section;      // R, A, I, J
  BondStiffness stiffness;  // kn A, ks A, ks J, kn I
  BondDamping damping;      // viscous coefficients (zero without damping)
};

enum class BondStatus : std::uint8_t { Intact = 0, Flagged = 1, Broken = 2 };

struct BondStore {
  // --- pair and constant data (nb) ---
  std::vector<std::uint32_t> first;   // particle i (i < j) [-]
  std::vector<std::uint32_t> second;  // particle j [-]
  std::vector<std::uint16_t> type;    // index into types [-]
  std::vector<double> restLength;     // L0, centre distance at creation [m]
  std::vector<std::uint32_t> constantsIndex;  // row of `constants` [-]

  // --- state carried between steps (nb) ---
  // (the vectors component by component: a run of consecutive bonds is evaluated in place)
  Vector3Column normal;                     // unit i -> j at the last update [-]
  std::vector<double> normalForce;          // Fn, compression positive [N]
  Vector3Column shearForce;                 // Fs on j [N]
  std::vector<double> twistMoment;          // Mt on j about n [N m]
  Vector3Column bendMoment;                 // Mb on j [N m]
  std::vector<BondStatus> status;           // intact, flagged this step, broken

  // (the stress test's sigma, tau and mode are not stored: they follow from the state,
  // BondSystem::assessment, and a row that is not written every step is memory traffic saved)

  // --- types and the distinct constants of their bonds ---
  std::vector<BondType> types;
  // (distinct constants: each row is used by at least one bond, and no two rows of one type are
  // equal; a compaction keeps the rows' order)
  std::vector<BondConstants> constants;
  // Changes whenever `constants` does (rows added, dropped or read), for tables derived from it.
  std::uint64_t constantsVersion() const { return m_constantsVersion; }

  std::size_t size() const { return first.size(); }
  // Constants of bond b, from its type and the two particles' radii, masses and moments of inertia at creation.
  const BondConstants& constantsOf(std::size_t b) const { return constants[constantsIndex[b]]; }
  const BondSection& section(std::size_t b) const { return constantsOf(b).section; }
  const BondStiffness& stiffness(std::size_t b) const { return constantsOf(b).stiffness; }
  const BondDamping& damping(std::size_t b) const { return constantsOf(b).damping; }
  std::uint16_t addType(const BondType& t);
  // Appends an intact, unloaded bond; returns its index. Requires i != j and a valid type. The
  // constants follow from the type, the radii, the masses and the moments of inertia of i and j.
  std::size_t add(std::uint32_t i, std::uint32_t j, double restLength, const Eigen::Vector3d& normal,
                  std::uint16_t type, double radiusI, double radiusJ, double massI, double massJ, double inertiaI,
                  double inertiaJ);
  BondState state(std::size_t b) const {
    BondState s;
    s.restLength = restLength[b];
    s.normal = normal[b];
    s.normalForce = normalForce[b];
    s.shearForce = shearForce[b];
    s.twistMoment = twistMoment[b];
    s.bendMoment = bendMoment[b];
    return s;
  }
  void setState(std::size_t b, const BondState& s) {
    normal.set(b, s.normal);
    normalForce[b] = s.normalForce;
    shearForce.set(b, s.shearForce);
    twistMoment[b] = s.twistMoment;
    bendMoment.set(b, s.bendMoment);
  }
  void reserve(std::size_t n);
  void clear();
  // Keeps bond b at row keep[b] (kIndexRemoved: dropped; order kept); newCount rows remain. Particle
  // indices are not touched (the caller renumbers first/second).
  void compact(const std::vector<std::uint32_t>& keep, std::size_t newCount);
  // Every row and the type table (types are checked against the rebuilt scene's).
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  // The rows by value: a new bond whose constants equal a row of its type (bit for bit) shares that
  // row. The index is a function of the bonds and their rows alone (rebuilt after a load or a
  // compaction), so a store read from a checkpoint shares rows exactly as the one that wrote it: a
  // resumed run keeps one row for a sheet of equal spheres, and writes the same checkpoint bytes.
  std::uint32_t constantsRow(std::uint16_t type, const BondConstants& c);
  void indexRows();
  std::unordered_multimap<std::uint64_t, std::uint32_t> m_rowsByValue;  // hash of (type, constants) -> row
  std::vector<std::uint16_t> m_rowType;  // each row's bond type
  bool m_rowsIndexed = false;
  std::uint64_t m_constantsVersion = 0;
};

}  // namespace icebond::ice
