#include "scenes/granular_bed_scene.h"

#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>

#include "runtime/output.h"
#include "runtime/scene_common.h"
#include "runtime/stepped_scene.h"

namespace icebond::scenes {

GranularBed buildGranularBed(const GranularBedSetup& s) {
  requireRange("particles", double(s.particles), 3 * 4 * 4, true, 5e7, true);
  checkMemoryEstimate(double(s.particles), 500.0, "parameter 'particles' = " + std::to_string(s.particles));
  requirePositive("diameter", s.diameter);
  requireRange("layers", s.layers, 1, true, 100, true);
  GranularBed bed;
  const double d = s.diameter, r = 0.5 * d;
  const double perLayer = double(s.particles) / s.layers;
  // square-ish layer, even row count so the periodic hcp stacking closes
  bed.perRow = int(std::lround(std::sqrt(perLayer)));
  bed.rows = int(std::lround(perLayer / bed.perRow));
  if (bed.rows % 2) ++bed.rows;
  bed.layers = s.layers;
  const double rowSpacing = d * std::sqrt(3.0) / 2.0;
  const double layerSpacing = d * std::sqrt(2.0 / 3.0);
  bed.boxX = bed.perRow * d;
  bed.boxY = bed.rows * rowSpacing;

  btx::IceWorldConfig wc;
  wc.timeStep = s.timeStep;
  wc.particles.gravity = {0, 0, -s.gravity};
  wc.particles.restitutionModel = s.restitutionModel;
  wc.particles.periodic.periodicX = wc.particles.periodic.periodicY = true;
  wc.particles.periodic.lower = {0, 0};
  wc.particles.periodic.upper = {bed.boxX, bed.boxY};
  wc.particles.skin = 0.1 * r;
  bed.world = std::make_unique<btx::IceWorld>(wc);
  auto& ps = bed.world->particles();
  ps.setMaterial(0, s.material);
  ps.store().reserve(std::size_t(bed.perRow) * bed.rows * bed.layers);
  // row by row, then along the row, then up the layers: touching spheres are near in index (laid out
  // layer by layer, a contact reached a whole layer in index), so each thread's share of particles and
  // contacts stays in its cache (the sheet's order, ice/ice_sheet.cpp)
  for (int row = 0; row < bed.rows; ++row)
    for (int k = 0; k < bed.perRow; ++k)
      for (int layer = 0; layer < bed.layers; ++layer) {
        // ABA: B layers shifted by (D/2, D sqrt(3)/6) into the hollows of A
        const bool b = layer % 2 == 1;
        const double shiftX = b ? 0.5 * d : 0.0;
        const double shiftY = b ? d * std::sqrt(3.0) / 6.0 : 0.0;
        const double x = (k + 0.25 + (row % 2 ? 0.5 : 0.0)) * d + shiftX;
        const double y = (row + 0.25) * rowSpacing + shiftY;
        Eigen::Vector3d c(x, y, r + layer * layerSpacing);
        wc.particles.periodic.wrap(c);
        ps.addParticle(c, r);
      }
  btTransform pose;
  pose.setIdentity();
  bed.world->createBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btx::BodyKind::Static, 0, pose,
                        &s.material);
  return bed;
}

namespace {

void declareBed(Parameters& p) {
  p.integer("particles", 30000, "sphere count (rounded to 3 x per-row x rows)", 48, 50'000'000);
  p.positive("diameter", 0.76, "m", "sphere diameter");
  p.real("dt", 5e-5, "s", "time step", 0.0, 10.0, false, true);  // the range the world enforces
  p.positive("duration", 0.5, "s", "simulated time");
  p.positive("output-interval", 0.01, "s", "time-series sample interval");
  p.integer("layers", 3, "close-packed layers", 1, 100);
  declareMaterial(p, "ice", ice::defaultIce());
  declareRestitutionModel(p);
}

// The bed as a stepped scene (runtime/stepped_scene.h): progress, checkpoints, SIGINT/SIGTERM and
// resume come from the one loop that runs spar-ice.
class GranularBedScene final : public SteppedScene {
 public:
  void build(const RunContext& ctx) override {
    const Parameters& p = ctx.params;
    m_outDir = ctx.outDir;
    GranularBedSetup s;
    s.particles = p.getInteger("particles");
    s.diameter = p.getReal("diameter");
    s.timeStep = p.getReal("dt");
    s.layers = int(p.getInteger("layers"));
    s.material = readMaterial(p, "ice", "ice");
    s.restitutionModel = readRestitutionModel(p);
    m_duration = p.getReal("duration");
    m_outputInterval = p.getReal("output-interval");
    requireStepsFor(m_duration, s.timeStep);
    m_bed = buildGranularBed(s);
    btx::IceWorld& world = *m_bed.world;
    if (ctx.log)
      *ctx.log << "granular-bed: " << world.particles().store().size() << " spheres (" << m_bed.perRow << " x "
               << m_bed.rows << " x " << m_bed.layers << "), periodic box " << m_bed.boxX << " x " << m_bed.boxY
               << " m\n";
    adviseTimeStep(world, 1.0, ctx);
  }
  void openOutputs(const RunContext& ctx, bool append) override {
    const Parameters& p = ctx.params;
    {
      // the outputs before the first row: 6 values a row (about 16 B each), 76 B a particle a snapshot
      const double rows = m_duration / m_outputInterval + 1.0;
      double bytes = rows * 6 * 16.0;
      if (ctx.vtkEvery > 0) bytes += (rows / ctx.vtkEvery + 1.0) * double(world().particles().store().size()) * 76.0;
      checkDiskEstimate(ctx.outDir, bytes,
                        "the outputs of 'duration' = " + p.getText("duration") + " s every 'output-interval' = " +
                            p.getText("output-interval") + " s" +
                            (ctx.vtkEvery > 0 ? " with --vtk-every " + std::to_string(ctx.vtkEvery) : std::string()));
    }
    m_csv.emplace(m_outDir / "timeseries.csv",
                  std::vector<std::string>{"time_s", "kinetic_energy_J", "contact_energy_J", "potential_energy_J",
                                           "mean_z_m", "contacts"},
                  append);
    m_vtkEvery = ctx.vtkEvery;
    if (m_vtkEvery > 0) {
      m_vtk.emplace(m_outDir);
      if (append) m_vtk->restore(m_vtkTimes);
    }
  }
  double timeStep() const override { return m_bed.world->config().timeStep; }
  double duration() const override { return m_duration; }
  double outputInterval() const override { return m_outputInterval; }
  double time() const override { return m_bed.world->time(); }
  void step() override { m_bed.world->step(); }
  void record(long) override {
    const auto& ps = world().particles();
    double meanZ = 0;
    for (const auto& x : ps.store().position) meanZ += x.z();
    meanZ /= double(ps.store().size());
    m_csv->row({world().time(), ps.kineticEnergy(), ps.contactElasticEnergy(), ps.gravitationalPotentialEnergy(),
                meanZ, double(ps.activeContactCount())});
    if (m_vtk && m_samples % m_vtkEvery == 0) m_vtk->write(world().time(), ps.store());
    ++m_samples;
  }
  void checkHealth() const override { m_bed.world->particles().checkFinite(m_bed.world->time()); }
  std::vector<std::filesystem::path> growingOutputs() const override { return {m_outDir / "timeseries.csv"}; }
  void flushOutputs() override {
    if (m_csv) m_csv->flush();
  }
  // Only a run that stopped early writes a summary: it says how far the time series goes.
  void writeSummary(const RunContext&, bool complete) override {
    if (complete) return;
    SummaryWriter sum(m_outDir / "summary.ini", "IceBond granular-bed scene (stopped early)");
    sum.add("complete", std::string("false"), "stopped before 'duration'; icebond resume continues it");
    sum.add("simulated_s", world().time());
  }
  void saveState(StateWriter& out) const override {
    out.tag("granular-bed");
    m_bed.world->saveState(out);
    out.write(m_samples);
    out.writeVector(m_vtk ? m_vtk->times() : std::vector<double>{});
  }
  void loadState(StateReader& in) override {
    in.expectTag("granular-bed");
    m_bed.world->loadState(in);
    in.read(m_samples);
    in.readVector(m_vtkTimes);
  }

 private:
  btx::IceWorld& world() const { return *m_bed.world; }
  std::filesystem::path m_outDir;
  GranularBed m_bed;
  double m_duration = 0.0, m_outputInterval = 0.0;
  std::optional<CsvWriter> m_csv;
  std::optional<VtkSeriesWriter> m_vtk;
  int m_vtkEvery = 0;
  std::int64_t m_samples = 0;
  std::vector<double> m_vtkTimes;  // snapshot times at the checkpoint (a resume restores the .pvd)
};

int runBedScene(const RunContext& ctx) {
  GranularBedScene scene;
  return runSteppedScene(scene, ctx);
}

int runBedBench(const BenchArgs& a) {
  std::ostream& log = a.log ? *a.log : std::cout;
  GranularBedSetup s;
  s.particles = a.particles;
  GranularBed bed = buildGranularBed(s);
  btx::IceWorld& world = *bed.world;
  const std::size_t n = world.particles().store().size();
  log << "granular-bed: " << n << " spheres (" << bed.perRow << " x " << bed.rows << " x " << bed.layers
      << "), dt = " << s.timeStep << " s, " << a.steps << " steps\n";
  world.step();  // first step builds the neighbour list; not timed
  const auto start = std::chrono::steady_clock::now();
  {
    // a progress line every few seconds on long runs (it costs nothing measurable)
    Progress progress(&log, "granular-bed", world.time() + double(a.steps) * world.config().timeStep, false, world.time());
    for (long k = 0; k < a.steps; ++k) {
      world.step();
      progress.update(world.time());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  world.particles().checkFinite(world.time());
  const auto& t = world.timings();
  log << "wall " << seconds << " s; phases:";
  for (int ph = 0; ph < btx::PhaseTimings::Count; ++ph)
    log << " " << btx::PhaseTimings::name(ph) << "=" << std::setprecision(3) << t.seconds[ph] << "s";
  log << "\nneighbour builds " << world.particles().neighbors().buildCount() << ", contacts "
      << world.particles().activeContactCount() << "\n";
  log << std::setprecision(6) << "particle_steps_per_s=" << double(n) * double(a.steps) / seconds << "\n";
  return 0;
}

const SceneRegistrar kBedScene(SceneDefinition{"granular-bed", "3 hcp layers of ice spheres on a plane, periodic in x, y",
                                               declareBed, runBedScene,
                                               [] { return std::unique_ptr<SteppedScene>(new GranularBedScene()); },
                                               /*writesVtk=*/true});
const SceneRegistrar kBedBench(BenchDefinition{"granular-bed", "the LIGGGHTS comparison case", runBedBench});

}  // namespace
}  // namespace icebond::scenes
