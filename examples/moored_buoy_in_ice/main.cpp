// A user's coupled scene, out of tree: a moored ice-breaking buoy of one's own (buoy.ini, its lines in
// buoy_mooring.dat) in level ice that an ice feed keeps bringing. As a SteppedScene it gets from the
// installed runtime what the built-in scenes get: time series, summary.ini, the broken-bond log, VTK
// snapshots, checkpoints, resume, progress lines and SIGINT/SIGTERM handling (docs/api.md).
//   moored_buoy_in_ice run DIR [key=value ...]  |  resume DIR [DURATION]  |  help
#include <algorithm>
#include <cmath>
#include <optional>

#include "bullet_ext/shape_contact.h"
#include "floater/floater.h"
#include "ice/bond_system.h"
#include "ice/ice_feed.h"
#include "ice/lattice_stability.h"
#include "mooring/mooring_system.h"
#include "runtime/bond_output.h"
#include "runtime/output.h"
#include "runtime/scene_common.h"
#include "runtime/scene_snapshots.h"
#include "runtime/stepped_scene.h"

using namespace icebond;
using namespace icebond::scenes;

namespace {

void declareBuoyInIce(Parameters& p) {
  p.text("floater", BUOY_FILE, "floater definition file (docs/floaters.md)");
  p.real("ice-thickness", 0.6, "m", "level-ice thickness (2 bonded layers)", 0.1, 5.0);
  p.real("ice-speed", 0.3, "m/s", "drift speed of ice and water along +x", 0.01, 5.0);
  p.real("upstream-length", 5.0, "m", "initial sheet length upstream of the buoy (to the feed)", 1.0, 100.0);
  p.positive("duration", 2.4, "s", "simulated time (two columns fed at the default speed)");
  p.positive("output-interval", 0.01, "s", "time-series sample interval (ice loads averaged over it)");
}

class BuoyInIce final : public SteppedScene {
 public:
  // Everything here follows from the parameters: a resume rebuilds it, then loads the state.
  void build(const RunContext& ctx) override {
    const Parameters& p = ctx.params;
    m_dir = ctx.outDir;
    m_duration = p.getReal("duration");
    m_interval = p.getReal("output-interval");
    const FloaterModel buoy = prepareFloater(readFloaterFile(p.getText("floater")));  // checks it floats
    buoy.requireStaticStability("buoy-in-ice");
    const double speed = p.getReal("ice-speed"), radius = buoy.displacement.waterlineRadius;
    btx::IceWorldConfig wc;
    wc.particles.gravity = {0, 0, -buoy.definition.water.gravity};
    wc.particles.water.enabled = true;
    wc.particles.water.density = buoy.definition.water.density;
    wc.particles.water.current = {speed, 0, 0};  // the ice drifts with the water
    m_world = std::make_unique<btx::IceWorld>(wc);
    auto& ps = m_world->particles();
    ps.setMaterial(0, ice::defaultIce());
    m_hull = &btx::HullBody::create(*m_world, floaterHullDef(buoy, &m_steel));
    addFloaterLoads(*m_hull, buoy, {});  // hydrostatics, Morison drag, the catenary lines

    // the sheet upstream, 2 m wider than the buoy on each side, its lateral edges free
    ice::IceSheetSpec spec;
    spec.thickness = p.getReal("ice-thickness");
    spec.layers = 2;
    spec.lengthX = p.getReal("upstream-length");
    spec.widthY = 2.0 * radius + 4.0;
    spec.origin = {-radius - 1.0 - spec.lengthX, -0.5 * spec.widthY};  // clear of the hull
    m_bonds = std::make_shared<ice::BondSystem>();
    const ice::IceSheetInfo sheet = ice::buildIceSheet(ps, *m_bonds, spec);
    ps.addInteraction(m_bonds);
    auto& st = ps.store();
    for (auto& v : st.velocity) v = {speed, 0, 0};  // drifting from the start
    // the feed pushes the upstream columns and adds new ones there; ice past the buoy or the sides goes
    ice::IceFeedConfig fc;
    fc.speed = speed;
    fc.pushAlongXOnly = true;  // the pushed columns may heave and tilt: fewer start-up breaks there
    fc.removeBeyondX = 2.0 * radius;
    fc.removeBeyondAbsY = 0.5 * spec.widthY + 2.0 * sheet.diameter;
    m_feed = std::make_shared<ice::IceFeed>(fc, m_bonds);
    m_feed->attachSheet(ps, sheet);
    ps.addInteraction(m_feed);
    // the sheet's ragged edge 2 cm from the hull: each pass moves it by its clearance less 2 cm, which
    // closes at most that much normal to a sloped hull, so the passes approach the gap from outside
    for (int pass = 0; pass < 6; ++pass) {
      const double move = btx::smallestClearance(st.position, st.radius, m_hull->body()) - 0.02;
      for (auto& x : st.position) x.x() += move;
      m_feed->shiftBoundary(move);
    }
    // within half the lattice's stability limit, a whole number of steps per sample (exact sample times)
    m_world->setTimeStep(m_interval / std::ceil(m_interval / ice::stableLatticeTimeStep(ps, *m_bonds)));
    requireStepsFor(m_duration, timeStep());
  }
  void openOutputs(const RunContext& ctx, bool append) override {
    std::vector<std::string> columns = {"time_s",           "ice_Fx_N",     "ice_Fz_N",  "ice_My_Nm",
                                        "surge_m",          "heave_m",      "pitch_deg", "broken_bonds",
                                        "active_particles", "fed_particles"};
    for (const auto& c : m_hull->loadColumns()) columns.push_back(c);  // drag, line tensions
    m_csv.emplace(m_dir / "timeseries.csv", columns, append);
    m_broken.emplace(m_dir / "broken_bonds.csv", append, m_acc.brokenWritten);
    m_vtkEvery = ctx.vtkEvery;
    if (m_vtkEvery > 0) m_vtk.emplace(m_dir, SnapshotOptions{});
    if (m_vtk && append) m_vtk->restore(m_vtkTimes);  // scene.pvd keeps the snapshots before the checkpoint
  }
  double timeStep() const override { return m_world->config().timeStep; }
  double duration() const override { return m_duration; }
  double outputInterval() const override { return m_interval; }
  double time() const override { return m_world->time(); }
  void step() override {
    m_world->step();
    m_acc.sum += m_hull->iceWrench();
  }
  void record(long steps) override {
    if (steps > 0) {
      m_acc.mean = m_acc.sum / double(steps);
      m_acc.maxFx = std::max(m_acc.maxFx, m_acc.mean(0));
    }
    m_acc.sum.setZero();
    const hydro::Vector6d& x = m_hull->state().position;
    const auto& st = m_world->particles().store();
    std::vector<double> row = {time(), m_acc.mean(0), m_acc.mean(2),    m_acc.mean(4),
                               x(0),   x(2),          x(4) * 180 / M_PI};
    row.insert(row.end(),
               {double(m_bonds->brokenCount()), double(st.size()), double(m_feed->fedParticles())});
    m_hull->loadValues(row);
    m_csv->row(row);
    m_broken->write(*m_bonds);
    m_acc.brokenWritten = m_broken->rows();
    if (m_vtk && m_acc.samples % m_vtkEvery == 0)
      m_vtk->write(time(), {&st, m_bonds.get(), &m_hull->body(), m_hull->findLoad<mooring::MooringSystem>()});
    ++m_acc.samples;
  }
  void checkHealth() const override {
    m_world->particles().checkFinite(time());
    if (!m_hull->state().position.allFinite())
      throw std::runtime_error("the buoy's pose is not finite at t = " + std::to_string(time()) + " s");
  }
  std::vector<std::filesystem::path> growingOutputs() const override {
    return {m_dir / "timeseries.csv", m_dir / "broken_bonds.csv"};
  }
  void flushOutputs() override {
    if (m_csv) m_csv->flush();
  }
  void writeSummary(const RunContext&, bool complete) override {
    SummaryWriter s(m_dir / "summary.ini", "moored_buoy_in_ice results");
    s.add("complete", complete ? "true" : "false", complete ? "" : "the run stopped early");
    s.add("simulated_s", time());
    s.add("max_ice_Fx_N", m_acc.maxFx, "largest output-interval mean");
    s.add("broken_bonds", double(m_bonds->brokenCount()));
    s.add("fed_particles", double(m_feed->fedParticles()));
    s.add("final_surge_m", m_hull->state().position(0));
    s.add("particle_state_hash", std::to_string(m_world->particles().stateHash()),
          "FNV-1a of every particle's position and velocity bits: equal only in bitwise-equal runs");
  }
  // The world saves itself (particles, bonds, feed, hull, lines); the scene adds its own accumulators.
  void saveState(StateWriter& out) const override {
    out.tag("buoy-in-ice");
    m_world->saveState(out);
    out.write(m_acc);
    out.writeVector(m_vtk ? m_vtk->times() : std::vector<double>{});
  }
  void loadState(StateReader& in) override {
    in.expectTag("buoy-in-ice");
    m_world->loadState(in);
    in.read(m_acc);
    in.readVector(m_vtkTimes);
  }

 private:
  std::filesystem::path m_dir;
  double m_duration = 0.0, m_interval = 0.0;          // [s]
  const ice::Material m_steel = ice::defaultSteel();  // the hull's, in ice contact
  std::unique_ptr<btx::IceWorld> m_world;
  btx::HullBody* m_hull = nullptr;  // owned by the world
  std::shared_ptr<ice::BondSystem> m_bonds;
  std::shared_ptr<ice::IceFeed> m_feed;
  std::optional<CsvWriter> m_csv;
  std::optional<BrokenBondsWriter> m_broken;
  std::optional<SceneSnapshotWriter> m_vtk;
  int m_vtkEvery = 0;
  std::vector<double> m_vtkTimes;                    // snapshot times at the checkpoint
  struct Accumulators {                              // written whole to checkpoints: plain data, no padding
    hydro::Vector6d sum = hydro::Vector6d::Zero();   // ice wrench summed over this interval [N, N m]
    hydro::Vector6d mean = hydro::Vector6d::Zero();  // mean of the last interval
    double maxFx = 0.0;                              // largest interval mean [N]
    std::int64_t samples = 0;
    std::uint64_t brokenWritten = 0;  // rows in broken_bonds.csv
  } m_acc;
};

// Registered by name, so that resumeRun() can rebuild the scene a checkpoint names (no run function:
// runScene and resumeRun drive a stepped scene).
const SceneRegistrar kBuoyInIce(SceneDefinition{
    "buoy-in-ice", "a moored ice-breaking buoy in fed level ice", declareBuoyInIce, nullptr,
    [] { return std::unique_ptr<SteppedScene>(new BuoyInIce()); }, /*writesVtk=*/true});

}  // namespace

// run DIR [key=value ...] | resume DIR [DURATION] | help: a snapshot every 20 samples, a checkpoint every
// 0.25 s simulated and at the end (so that a run can be extended)
int main(int argc, char** argv) {
  return sceneMain(argc, argv, "buoy-in-ice", {.vtkEvery = 20, .checkpointEvery = 0.25});
}
