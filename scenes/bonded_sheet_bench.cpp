// `icebond bench bonded-sheet --particles N [--steps S] [--threads T]`: a floating 3-layer level-ice
// sheet (h = 2 m, D = 0.7596 m, every touching pair bonded) in still water under gravity, stepped by
// the full IceWorld step. Prints particle-steps and bond-updates per second (last line
// particle_steps_per_s=<value>).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include "bullet_ext/ice_world.h"
#include "ice/bond_system.h"
#include "ice/ice_sheet.h"
#include "ice/lattice_stability.h"
#include "runtime/scene_common.h"
#include "runtime/scene_registry.h"

namespace icebond::scenes {
namespace {

int runBondedSheetBench(const BenchArgs& a) {
  std::ostream& log = a.log ? *a.log : std::cout;
  requireRange("particles", double(a.particles), 27, true, 5e7, true);
  const double h = 2.0;
  const int layers = 3;
  const double d = ice::sheetParticleDiameter(h, layers);
  // square sheet: perRow x rows per layer, rows D sqrt(3)/2 apart
  const double perLayer = double(a.particles) / layers;
  const int perRow = std::max(3, int(std::lround(std::sqrt(perLayer * std::sqrt(3.0) / 2.0))));
  const int rows = std::max(3, int(std::lround(perLayer / perRow)));

  btx::IceWorldConfig wc;
  wc.particles.water.enabled = true;
  ice::IceSheetSpec spec;
  spec.thickness = h;
  spec.layers = layers;
  spec.perRow = perRow;
  spec.rows = rows;
  spec.bond.dampingRatio = 0.1;
  // the step the scenes use: half the bonded lattice's computed stability limit (ice/lattice_stability.h),
  // computed on a patch of at most 40 x 40 x 3 of the same lattice: a uniform sheet's limit has converged
  // there (docs/bonds.md: 2,400 and 10^6 particles agree within 0.1 %), and the full sheet's Lanczos
  // vectors would raise a 10^6-particle run's peak memory by ~150 MB
  double dt = 0.0;
  {
    ice::IceSheetSpec patch = spec;
    patch.perRow = std::min(perRow, 40);
    patch.rows = std::min(rows, 40);
    btx::IceWorldConfig pc = wc;
    pc.timeStep = 1e-5;  // unused: only the lattice is assessed
    btx::IceWorld patchWorld(pc);
    auto patchBonds = std::make_shared<ice::BondSystem>();
    ice::buildIceSheet(patchWorld.particles(), *patchBonds, patch);
    patchWorld.particles().addInteraction(patchBonds);
    dt = ice::stableLatticeTimeStep(patchWorld.particles(), *patchBonds);
  }
  wc.timeStep = dt;
  auto world = std::make_unique<btx::IceWorld>(wc);
  auto& ps2 = world->particles();
  auto bonds = std::make_shared<ice::BondSystem>();
  const ice::IceSheetInfo info = ice::buildIceSheet(ps2, *bonds, spec);
  ps2.addInteraction(bonds);
  // a little motion so that the bonds carry load: a slow heave and drift of the whole sheet
  for (auto& v : ps2.store().velocity) v = Eigen::Vector3d(0.5, 0.0, 0.05);

  const std::size_t n = info.particleCount;
  log << "bonded-sheet: " << n << " particles (" << perRow << " x " << rows << " x " << layers << ", D = " << d
      << " m), " << info.bondCount << " bonds, dt = " << dt << " s, " << a.steps << " steps\n";
  world->step();  // first step builds the neighbour list; not timed
  const std::uint64_t updates0 = bonds->bondUpdates();
  const auto start = std::chrono::steady_clock::now();
  {
    // a progress line every few seconds on long runs (it costs nothing measurable)
    Progress progress(&log, "bonded-sheet", world->time() + double(a.steps) * dt, false, world->time());
    for (long k = 0; k < a.steps; ++k) {
      world->step();
      progress.update(world->time());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ps2.checkFinite(world->time());
  const double updates = double(bonds->bondUpdates() - updates0);
  const auto& t = world->timings();
  log << "wall " << seconds << " s; phases:";
  for (int ph = 0; ph < btx::PhaseTimings::Count; ++ph)
    log << " " << btx::PhaseTimings::name(ph) << "=" << std::setprecision(3) << t.seconds[ph] << "s";
  log << "\nbroken bonds " << bonds->brokenCount() << ", neighbour builds " << ps2.neighbors().buildCount() << "\n";
  log << std::setprecision(6) << "bond_updates_per_s=" << updates / seconds << "\n";
  log << "particle_steps_per_s=" << double(n) * double(a.steps) / seconds << "\n";
  return 0;
}

const SceneRegistrar kBondedSheetBench(BenchDefinition{
    "bonded-sheet", "a floating 3-layer bonded level-ice sheet (bond evaluation throughput)", runBondedSheetBench});

}  // namespace
}  // namespace icebond::scenes
