// Scene `spar-ice`: the main job. Bonded level ice drifts in +x against the moored reference Arctic
// Spar (Jang & Kim 2021): ice particles with parallel bonds that break, Hertz–Mindlin contact with the
// hull's 40-degree cone, hull hydrostatics, drag and the 14-line mooring, all in one time loop.
//
// Domain (DESIGN.md section 7, docs/ice_feed.md): a bounded region around the hull in which the sheet
// is semi-infinite. The sheet starts upstream of the hull with its leading edge `ice-gap` from the
// cone; an ice feed inserts bonded lattice columns at the upstream boundary at the drift speed and
// removes particles that pass `downstream-length` behind the hull axis; y is periodic by default.
// Default sizes follow from the sheet's characteristic length l = (E h^3 / (12 (1 - nu^2) rho_w g))^(1/4):
// width >= waterline diameter + 2 l, upstream length >= l, removal l behind the waterline.
//
// Outputs: timeseries.csv (ice wrench on the hull about the reference point, averaged over each
// output interval; hull motions; mooring top tensions; bond, contact and particle counts),
// broken_bonds.csv, scene.ini, summary.ini, checkpoint.bin (with --checkpoint-every or on SIGINT /
// SIGTERM; `icebond resume DIR` continues), and with --vtk-every N particle snapshots.
#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "common/decimal.h"
#include "bullet_ext/hull_body.h"
#include "bullet_ext/shape_contact.h"
#include "ice/bond_system.h"
#include "ice/ice_feed.h"
#include "ice/ice_sheet.h"
#include "ice/lattice_stability.h"
#include "mooring/mooring_system.h"
#include "floater/arctic_spar.h"
#include "calibration/bond_calibration.h"
#include "floater/floater.h"
#include "runtime/bond_output.h"
#include "runtime/output.h"
#include "runtime/scene_snapshots.h"
#include "runtime/scene_common.h"
#include "scenes/spar_ice_scene.h"
#include "runtime/stepped_scene.h"
#include "runtime/window_statistics.h"

namespace icebond::scenes {

double characteristicLength(double youngsModulus, double poissonRatio, double thickness, double waterDensity,
                            double gravity) {
  return std::pow(youngsModulus * thickness * thickness * thickness /
                      (12.0 * (1.0 - poissonRatio * poissonRatio) * waterDensity * gravity),
                  0.25);
}

SparIceDomain sparIceDomain(const Parameters& p, double waterlineRadius, double waterDensity, double gravity) {
  SparIceDomain d;
  const double sheetModulus =
      p.has("ice-elastic-modulus") && p.getReal("ice-elastic-modulus") > 0 ? p.getReal("ice-elastic-modulus")
                                                                            : p.getReal("ice-youngs-modulus");
  d.characteristicLength = characteristicLength(sheetModulus, p.getReal("ice-poisson-ratio"),
                                                p.getReal("ice-thickness"), waterDensity, gravity);
  const double diameter = ice::sheetParticleDiameter(p.getReal("ice-thickness"), int(p.getInteger("ice-layers")));
  const double rowPitch = diameter * std::sqrt(3.0) / 2.0;
  const double l = d.characteristicLength;
  const double width = p.getReal("domain-width") > 0 ? p.getReal("domain-width") : 2.0 * waterlineRadius + 2.0 * l;
  // a periodic sheet needs an even row count (the hcp row pattern repeats every two rows)
  d.rows = std::max(2, int(std::ceil(width / rowPitch - 1e-9)));
  if (d.rows % 2) ++d.rows;
  d.width = d.rows * rowPitch;
  d.upstreamLength = p.getReal("upstream-length") > 0 ? p.getReal("upstream-length") : l;
  d.downstreamLength = p.getReal("downstream-length") > 0 ? p.getReal("downstream-length") : waterlineRadius + l;
  d.diameter = diameter;
  return d;
}

namespace {

// The bonds of the sheet: micro keys as given, or macro keys (E, sigma_f) through the calibration.
struct BondChoice {
  bool macro = false;
  double elasticModulus = 0.0;  // [Pa]
  ice::BondType type;           // calibrated modulus and strengths (macro)
};

void declareSparIce(Parameters& p);

BondChoice chooseBonds(const Parameters& p, std::ostream* log) {
  BondChoice c;
  const bool e = p.getReal("ice-elastic-modulus") > 0, f = p.getReal("ice-flexural-strength") > 0;
  if (!e && !f) return c;
  if (e != f)
    throw ParameterError(std::string("parameter '") + (e ? "ice-elastic-modulus" : "ice-flexural-strength") +
                         "' needs '" + (e ? "ice-flexural-strength" : "ice-elastic-modulus") +
                         "' too: the bonds are calibrated to both macro properties at once");
  // a key counts as given when it differs from its default (scene.ini, which a resume reads, lists every
  // key). The macro keys' defaults are the paper's base ice; micro keys given with the macro keys at
  // their defaults choose the micro bonds (experts, and the workflow's explicit calibration)
  Parameters defaults;
  declareSparIce(defaults);
  auto given = [&](const char* key) { return p.isSet(key) && p.getReal(key) != defaults.getReal(key); };
  const char* micros[] = {"bond-youngs-modulus", "bond-strength", "bond-shear-strength", "ice-youngs-modulus"};
  const bool macroGiven = given("ice-elastic-modulus") || given("ice-flexural-strength");
  if (!macroGiven && std::any_of(std::begin(micros), std::end(micros), given)) return c;
  for (const char* micro : micros)
    if (given(micro))
      throw ParameterError(std::string("parameters '") + micro + "' and '" +
                           (std::string(micro) == "bond-strength" || std::string(micro) == "bond-shear-strength"
                                ? "ice-flexural-strength"
                                : "ice-elastic-modulus") +
                           "' both set the same property: give the macro keys (ice-elastic-modulus, "
                           "ice-flexural-strength) or the micro ones, not both");
  BondCalibrationRequest q;
  try {
    q = sheetCalibrationRequest(p.getReal("ice-thickness"), int(p.getInteger("ice-layers")),
                                                     p.getReal("ice-elastic-modulus"),
                                                     p.getReal("ice-flexural-strength"), p.getReal("ice-poisson-ratio"));
  } catch (const ParameterError& e) {
    throw ParameterError("the bond calibration's beam for 'ice-thickness' = " + p.getText("ice-thickness") +
                         " m, 'ice-layers' = " + p.getText("ice-layers") + ", 'ice-elastic-modulus' = " +
                         p.getText("ice-elastic-modulus") + " Pa, 'ice-flexural-strength' = " +
                         p.getText("ice-flexural-strength") + " Pa: " + e.what());
  }
  q.cacheDir = p.getText("calibration-cache");
  const BondCalibration r = calibrateBonds(q, log);
  if (!r.converged)
    throw std::runtime_error("the bond calibration for E = " + std::to_string(q.elasticModulus) + " Pa, sigma_f = " +
                             std::to_string(q.flexuralStrength) + " Pa did not converge in " +
                             std::to_string(r.bendingRuns) + " bending runs: " + r.failureReason +
                             " (icebond calibrate shows the runs)");
  if (log)
    *log << "spar-ice: bonds calibrated " << (r.fromCache ? "(from the cache " + r.cacheFile.string() + ")" : "now")
         << ": bond modulus " << r.bondYoungsModulus << " Pa, sigma_c " << r.bondStrength << " Pa, tau_c "
         << r.bondShearStrength << " Pa; the beam shows E " << r.beamModulus << " Pa, sigma_f " << r.flexuralStrength
         << " Pa\n";
  c.macro = true;
  c.elasticModulus = q.elasticModulus;
  c.type = calibratedBondType(r, q);
  return c;
}

// The hull's initial pose (issue 25 item 1): at rest, at the static equilibrium under an expected mean
// ice load (given, or the window mean of an earlier run or pilot), or at a given surge.
struct InitialOffset {
  std::string mode = "rest";
  hydro::Vector6d load = hydro::Vector6d::Zero();  // the applied mean ice load [N, N m]
  std::string source;                              // where the load came from
  hydro::Vector6d position = hydro::Vector6d::Zero();
  std::vector<std::string> notes;                  // "key = value  # comment" lines for scene.ini and summary.ini
  std::vector<std::pair<std::string, double>> summary;
};

// The mean ice load of an earlier spar-ice run: its statistics window's means (summary.ini), or for a
// run written before the window statistics existed, its whole-run means.
hydro::Vector6d meanIceLoadOfRun(const std::filesystem::path& dir, double& simulated, std::string& what) {
  const std::filesystem::path file = dir / "summary.ini";
  if (!std::filesystem::is_regular_file(file))
    throw ParameterError("parameter 'offset-from-run' = '" + dir.string() + "': no summary.ini there (a spar-ice run "
                         "directory is needed)");
  const std::map<std::string, std::string> kv = readKeyValues(file);
  auto number = [&](const std::string& key, double& v) {
    const auto it = kv.find(key);
    if (it == kv.end()) return false;
    if (parseDecimal(trimmed(it->second), v) != DecimalParse::Ok)
      throw ParameterError("parameter 'offset-from-run' = '" + dir.string() + "': summary.ini's '" + key + "' = '" +
                           it->second + "' is not a finite number");
    return true;
  };
  auto value = [&](const std::string& key, const std::string& old) {
    double v = 0.0;
    if (number(key, v) || number(old, v)) return v;
    throw ParameterError("parameter 'offset-from-run' = '" + dir.string() + "': summary.ini has no '" + key + "'");
  };
  hydro::Vector6d f = hydro::Vector6d::Zero();
  f(0) = value("ice_Fx_N_mean", "mean_ice_Fx_N");
  f(2) = value("ice_Fz_N_mean", "mean_ice_Fz_N");
  const bool windowed = number("ice_My_Nm_mean", f(4));
  simulated = 0.0;
  number("simulated_s", simulated);
  std::ostringstream w;
  w << dir.string() << " (" << simulated << " s simulated; ";
  double from = 0.0, to = 0.0;
  if (windowed && number("ice_Fx_N_from_s", from) && number("ice_Fx_N_to_s", to))
    w << "ice Fx window " << from << "-" << to << " s)";
  else
    w << "whole-run means, no ice My)";
  what = w.str();
  return f;
}

InitialOffset chooseInitialOffset(const Parameters& p, const btx::IceWorldConfig& wc,
                                  const std::function<btx::HullBodyDef()>& hullDef,
                                  const std::function<void(btx::HullBody&, bool)>& addLoads) {
  InitialOffset o;
  o.mode = p.getText("initial-offset");
  const bool fromRun = !p.getText("offset-from-run").empty();
  for (const char* key : {"offset-ice-Fx", "offset-ice-Fz", "offset-ice-My", "initial-surge"})
    if (p.getReal(key) != 0 && o.mode == "rest")
      throw ParameterError(std::string("parameter '") + key + "' = " + p.getText(key) +
                           " needs 'initial-offset' = mean-load or surge (it is rest)");
  if (fromRun && o.mode != "mean-load")
    throw ParameterError("parameter 'offset-from-run' needs 'initial-offset' = mean-load (it is " + o.mode + ")");
  if (o.mode == "rest") return o;
  if (o.mode == "surge" && p.getReal("offset-ice-Fx") != 0)
    throw ParameterError("parameter 'offset-ice-Fx' = " + p.getText("offset-ice-Fx") +
                         " is not used with 'initial-offset' = surge (initial-surge sets the surge): set one of them");
  if (fromRun) {
    for (const char* key : {"offset-ice-Fx", "offset-ice-Fz", "offset-ice-My"})
      if (p.getReal(key) != 0)
        throw ParameterError(std::string("parameters 'offset-from-run' and '") + key +
                             "' both give the mean ice load: set one of them");
    double simulated = 0.0;
    o.load = meanIceLoadOfRun(p.getText("offset-from-run"), simulated, o.source);
    o.summary.push_back({"offset_source_simulated_s", simulated});
  } else {
    o.load(0) = o.mode == "mean-load" ? p.getReal("offset-ice-Fx") : 0.0;
    o.load(2) = p.getReal("offset-ice-Fz");
    o.load(4) = p.getReal("offset-ice-My");
    o.source = "given";
  }
  // a scratch world holds the same hull and loads (quasi-static lines) for the solve
  btx::IceWorld scratch(wc);
  btx::HullBodyDef def = hullDef();
  hydro::StaticEquilibriumOptions so;
  if (o.mode == "surge") {
    def.initialPosition(0) = p.getReal("initial-surge");
    so.free = {false, false, true, false, true, false};
  }
  btx::HullBody& hull = btx::HullBody::create(scratch, def);
  addLoads(hull, false);
  const hydro::StaticEquilibrium eq = hull.staticEquilibrium(o.load, so);
  if (!eq.converged || !eq.position.allFinite())
    throw ParameterError("the hull's static equilibrium under the mean ice load (Fx " + std::to_string(o.load(0)) +
                         " N, Fz " + std::to_string(o.load(2)) + " N, My " + std::to_string(o.load(4)) +
                         " N m) was not found in " + std::to_string(eq.iterations) +
                         " Newton steps: is the load beyond what the mooring holds?");
  o.position = eq.position;
  auto note = [&](const std::string& key, double v, const std::string& comment) {
    std::ostringstream line;
    line.precision(10);
    line << key << " = " << v << "  # " << comment;
    o.notes.push_back(line.str());
    o.summary.push_back({key, v});
  };
  note("hull-start-surge", o.position(0), "[m] static equilibrium (" + o.mode + ")");
  note("hull-start-heave", o.position(2), "[m]");
  note("hull-start-pitch", o.position(4) * 180.0 / M_PI, "[deg]");
  note("offset-load-Fx", o.load(0), "[N] mean ice load balanced at the start, from " + o.source);
  note("offset-load-Fz", o.load(2), "[N]");
  note("offset-load-My", o.load(4), "[N m]");
  note("offset-surge-stiffness", eq.stiffness(0, 0), "[N/m] -dFx/dx of the rest loads there");
  return o;
}

void declareSparIce(Parameters& p) {
  // (the ranges are those the scene's parts enforce, so that --help shows them: the calibration beam's
  // thickness, the feed's speed, the bond store's strengths)
  p.real("ice-thickness", 2.0, "m", "level-ice thickness h (particle diameter from Eq. 8)", 0.05, 100.0);
  p.integer("ice-layers", 3, "close-packed layers through the thickness", 1, 10);
  p.real("ice-speed", 0.5, "m/s", "drift speed along +x (the paper: 0.1, 0.3, 0.5)", 0.0, 100.0, false, true);
  p.real("ice-ramp-time", 0.0, "s", "the drift speed (the driven columns and the water current) rises smoothly from 0 "
         "to ice-speed over this time, from a sheet at rest (0: the sheet starts at ice-speed)", 0.0, 1e4);
  p.text("feed", "yes", "continuous ice feed at the upstream boundary (no: the initial sheet only)", {"yes", "no"});
  p.real("domain-width", 0.0, "m", "domain width along y (0: waterline diameter + 2 l, l the characteristic length)",
         0.0, 1e5);
  p.real("upstream-length", 0.0, "m", "initial sheet length upstream of the hull, the feed boundary (0: l)", 0.0, 1e5);
  p.real("downstream-length", 0.0, "m", "particles beyond this x behind the hull axis are removed (0: waterline radius + l)",
         0.0, 1e5);
  p.text("initial-sheet", "channel",
         "channel: the sheet fills the domain except a straight-edged channel as wide as the cone behind the hull's "
         "front (the particle count starts near its plateau); upstream: only the sheet upstream of the hull",
         {"channel", "upstream"});
  p.text("lateral-boundary", "periodic", "y boundary of the domain: periodic, or free edges (particles beyond |y| > "
         "width/2 + 2 D are removed)", {"periodic", "free"});
  p.real("ice-gap", 0.02, "m", "initial clearance between the nearest ice particle and the hull", 0.0, 50.0);
  p.integer("driven-rows", 2, "upstream lattice columns moved at the drift speed (the pushing boundary)", 1, 50);
  p.text("feed-push", "rigid", "the driven columns: rigid (their whole motion prescribed), x (only their velocity "
         "along the drift; heave, sway and rotation follow the forces) or sheet (each lattice row's mean velocity along "
         "the drift held; heave and tilt restrained by the end stiffness of the semi-infinite floating sheet beyond "
         "the boundary; docs/ice_feed.md)", {"rigid", "x", "sheet"});
  p.real("ice-elastic-modulus", 4e9, "Pa", "the sheet's elastic modulus E (macro; with ice-flexural-strength the bonds "
         "are calibrated to it on the four-point beam, cached; also the particles' contact modulus; the default is the "
         "paper's base ice; 0 with ice-flexural-strength = 0: the micro bond keys)", 0.0, 1e12);
  p.real("ice-flexural-strength", 0.75e6, "Pa", "the sheet's flexural strength sigma_f (macro; with ice-elastic-modulus; "
         "the default is the paper's base ice)", 0.0, 1e9);
  p.text("calibration-cache", "", "folder of the calibration cache (empty: $ICEBOND_CALIBRATION_CACHE, "
         "$XDG_CACHE_HOME/icebond/calibration or ~/.cache/icebond/calibration)");
  p.real("bond-youngs-modulus", 0.0, "Pa", "bond modulus E in kn = E / D (micro, for experts; 0: ice-youngs-modulus)",
         0.0, 1e12);
  p.real("bond-strength", 0.49e6, "Pa", "critical bond stress sigma_c (and tau_c unless bond-shear-strength)", 0.0,
         1e12, false, true);
  p.real("bond-shear-strength", 0.0, "Pa", "critical bond shear stress tau_c (0: = bond-strength)", 0.0, 1e9);
  p.real("bond-damping", 0.0, "-", "viscous bond damping ratio", 0.0, 1.0);
  declareMaterial(p, "ice", ice::defaultIce());
  declareMaterial(p, "hull", ice::defaultSteel());
  p.positive("water-drag-coefficient", 0.5, "-", "drag coefficient of ice particles in water");
  p.text("floater", "arctic-spar",
         "floater definition file (docs/floaters.md); arctic-spar: the shipped reference Arctic Spar; design: the "
         "built-in design calculation");
  p.text("mooring", "catenary",
         "line model of the floater's MoorDyn mooring: quasi-static catenary or lumped-mass lines (spring: the "
         "design's linear stand-in, floater=design only)",
         {"catenary", "lumped-mass", "spring"});
  p.text("initial-offset", "rest",
         "the hull's start: rest (at its still-water equilibrium); mean-load (the static equilibrium in surge, heave and "
         "pitch under the mean ice load offset-ice-Fx/Fz/My or that of offset-from-run, lines in their static shape "
         "there); surge (at initial-surge, heave and pitch in static equilibrium under offset-ice-Fz/My)",
         {"rest", "mean-load", "surge"});
  p.real("initial-surge", 0.0, "m", "with initial-offset = surge: the hull's surge at the start", -1e3, 1e3);
  p.real("offset-ice-Fx", 0.0, "N", "with initial-offset = mean-load: the expected mean ice force along x", -1e10, 1e10);
  p.real("offset-ice-Fz", 0.0, "N", "with initial-offset = mean-load or surge: the expected mean ice force along z",
         -1e10, 1e10);
  p.real("offset-ice-My", 0.0, "N m", "with initial-offset = mean-load or surge: the expected mean ice moment about y "
         "(reference point)", -1e12, 1e12);
  p.text("offset-from-run", "", "with initial-offset = mean-load: a previous spar-ice run (or a short pilot) whose "
         "summary.ini gives the mean ice load (its statistics window) in place of offset-ice-Fx/Fz/My");
  p.real("dt", 0.0, "s", "time step (0: at most dt-fraction of the bonded lattice's computed stability limit, a whole "
         "number of steps per output interval; docs/bonds.md)", 0.0, 1.0);
  p.real("dt-fraction", ice::kStableStepFraction, "-",
         "with dt = 0: the derived step's largest fraction of the stability limit (time-step studies; the undamped "
         "lattice blows up at 1)", 0.0, 0.95, false, true);
  p.positive("duration", 1.5, "s", "simulated time (the paper's cases: 300 s)");
  p.positive("output-interval", 0.01, "s", "time-series sample interval (ice loads averaged over it)");
  p.text("vtk-bonds", "yes",
         "--vtk-every snapshots hold the intact bonds as lines with sigma/sigma_c and tau/tau_c (about 2/3 of a "
         "snapshot's bytes; docs/visualisation.md)",
         {"yes", "no"});
  p.integer("vtk-stride", 1, "--vtk-every snapshots hold every N-th particle and the bonds between them", 1, 1000000);
  declareRestitutionModel(p);
}

class SparIceScene final : public SteppedScene {
 public:
  void build(const RunContext& ctx) override;
  void openOutputs(const RunContext& ctx, bool append) override;
  double timeStep() const override { return m_world->config().timeStep; }
  double duration() const override { return m_duration; }
  double outputInterval() const override { return m_outputInterval; }
  double time() const override { return m_world->time(); }
  void step() override {
    // the ramp: the driven columns and the current at the step's mid-time speed (a function of time
    // alone, so a resumed run drives as the uninterrupted one does)
    if (m_feed->config().rampTime > 0.0 && time() < m_feed->config().rampTime + timeStep()) {
      const double u = m_feed->speedAt(time() + 0.5 * timeStep());
      auto& ps = m_world->particles();
      m_feed->drive(ps, u);
      ps.mutableConfig().water.current.x() = u;
    }
    m_world->step();
    m_iceSum += m_hull->iceWrench();
  }
  void record(long stepsInInterval) override;
  void checkHealth() const override { m_world->particles().checkFinite(m_world->time()); }
  std::string progressText() const override;
  std::vector<std::filesystem::path> growingOutputs() const override {
    return {m_outDir / "timeseries.csv", m_outDir / "broken_bonds.csv"};
  }
  void flushOutputs() override {
    if (m_csv) m_csv->flush();
  }
  void writeSummary(const RunContext& ctx, bool complete) override;
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;
  void reportStability(std::ostream& out) override;
  // Breaks of the pushing boundary, counted apart (issue 25 item 7): bonds that broke within
  // (driven-rows + 2) particle diameters of the feed boundary, where the driven columns and the first free
  // ones are. Counted over the break log so far (a resumed run recounts it; no state of its own).
  std::size_t countBoundaryBreaks() {
    const auto& events = m_bonds->events();
    const double reach = m_feed->boundaryX() + (m_feed->config().drivenColumns + 2) * m_domain.diameter;
    for (; m_boundaryCounted < events.size(); ++m_boundaryCounted)
      m_boundaryBroken += events[m_boundaryCounted].position.x() < reach;
    return m_boundaryBroken;
  }
  // for the benchmark
  btx::IceWorld& world() { return *m_world; }
  btx::HullBody& hull() { return *m_hull; }

 private:
  std::filesystem::path m_outDir;
  std::ostream* m_log = nullptr;
  double m_duration = 0.0, m_outputInterval = 0.0;
  std::optional<CoupledArcticSparDesign> m_coupled;  // floater=design only
  ArcticSparDesign m_design;                          // floater=design only
  std::optional<FloaterModel> m_floater;              // a floater definition (the default: the Arctic Spar's)
  hydro::HullProfile m_profile;                       // the hull's (z, r) profile
  double m_waterlineRadius = 0.0, m_hullMass = 0.0;   // [m], [kg]
  SparIceDomain m_domain;
  InitialOffset m_offset;
  std::unique_ptr<btx::IceWorld> m_world;
  ice::Material m_hullMaterial;
  btx::HullBody* m_hull = nullptr;
  std::shared_ptr<ice::BondSystem> m_bonds;
  std::shared_ptr<ice::IceFeed> m_feed;
  ice::IceSheetInfo m_sheet;
  std::size_t m_initialParticles = 0, m_initialBonds = 0;
  double m_stabilityLimit = 0.0;  // of the bonded lattice at set-up [s]
  std::vector<std::string> m_derived;  // "key = value  # note" lines for scene.ini and the log
  // outputs
  std::optional<CsvWriter> m_csv;
  std::optional<BrokenBondsWriter> m_broken;
  std::optional<SceneSnapshotWriter> m_vtk;
  SnapshotOptions m_vtkOptions;
  int m_vtkEvery = 0;
  std::vector<double> m_row, m_loadValues;
  // accumulated results (state: saved in checkpoints)
  hydro::Vector6d m_iceSum = hydro::Vector6d::Zero();   // ice wrench summed over the current interval
  hydro::Vector6d m_iceMean = hydro::Vector6d::Zero();  // mean of the last interval
  hydro::Vector6d m_iceMax = hydro::Vector6d::Constant(-1e300);
  hydro::Vector6d m_iceAll = hydro::Vector6d::Zero();   // sum over all steps
  std::int64_t m_samples = 0, m_stepsSummed = 0;
  std::uint64_t m_brokenWritten = 0;
  std::vector<double> m_vtkTimes;  // snapshot times at the checkpoint (a resume restores the .pvd)
  std::size_t m_boundaryCounted = 0, m_boundaryBroken = 0;  // break events looked at, and those at the boundary
};

namespace {
// sin of the hull surface's angle from the horizontal where the profile crosses still water (the
// segment just above z = 0 when a station sits exactly there)
double waterlineSurfaceSine(const hydro::HullProfile& profile) {
  const auto& st = profile.stations();
  for (std::size_t i = 1; i < st.size(); ++i)
    if (st[i].z > 0.0) {
      const double dz = st[i].z - st[i - 1].z, dr = st[i].radius - st[i - 1].radius;
      return dz / std::sqrt(dz * dz + dr * dr);
    }
  return 1.0;
}
}  // namespace

void SparIceScene::build(const RunContext& ctx) {
  const Parameters& p = ctx.params;
  m_outDir = ctx.outDir;
  m_log = ctx.log;
  m_duration = p.getReal("duration");
  m_outputInterval = p.getReal("output-interval");

  // the floater: a definition file (floater/floater.h), or the built-in design (hull and mooring
  // designed together, floater/arctic_spar.h)
  const std::string mooringKind = p.getText("mooring");
  m_vtkOptions.bondLines = p.getText("vtk-bonds") == "yes";
  m_vtkOptions.stride = int(p.getInteger("vtk-stride"));
  const std::string floater = p.getText("floater");
  hydro::WaterProperties water;
  if (floater != "design") {
    m_floater = prepareFloater(readFloaterFile(resolveFloaterFile(floater)));
    m_floater->requireStaticStability("spar-ice");
    if (mooringKind == "spring")
      throw ParameterError("parameter 'mooring' = spring is the built-in design's stand-in (floater=design); floater '" +
                           floater + "' brings its own mooring");
    if (m_floater->definition.mooring != FloaterMooring::MoorDyn && p.given("mooring"))
      throw ParameterError("parameter 'mooring' = " + mooringKind + " chooses the line model of a MoorDyn mooring; the "
                           "floater '" + m_floater->definition.name + "' has none");
    water = m_floater->definition.water;
    m_profile = m_floater->definition.profile;
    m_waterlineRadius = m_floater->displacement.waterlineRadius;
    m_hullMass = m_floater->definition.mass.mass;
    for (const auto& w : m_floater->warnings)
      if (m_log) *m_log << "warning: floater '" << m_floater->definition.name << "': " << w << "\n";
  } else {
    ArcticSparInputs sparInputs;
    if (mooringKind == "spring") {
      m_design = designArcticSpar(sparInputs);
    } else {
      m_coupled = designArcticSparWithMooring(sparInputs);
      m_design = m_coupled->hull;
    }
    water = m_design.inputs.water;
    m_profile = m_design.profile;
    m_waterlineRadius = m_design.waterlineRadius;
    m_hullMass = m_design.mass;
  }
  m_domain = sparIceDomain(p, m_waterlineRadius, water.density, water.gravity);
  const bool periodic = p.getText("lateral-boundary") == "periodic";
  const double d = m_domain.diameter, r = 0.5 * d, rowPitch = d * std::sqrt(3.0) / 2.0;
  // the initial sheet's length along x: upstream of the hull, and with the channel on to the removal line
  const bool channel = p.getText("initial-sheet") == "channel";
  const double gap = p.getReal("ice-gap");
  const double sheetLength =
      m_domain.upstreamLength + (channel ? m_waterlineRadius + gap + m_domain.downstreamLength : 0.0);
  // the sheet's memory first, before a calibration that a sheet too fine for the machine would waste
  checkMemoryEstimate(double(p.getInteger("ice-layers")) * m_domain.rows * (sheetLength / d + 1.0),
                      kBondedSheetBytesPerParticle,
                      "the sheet of 'ice-thickness' = " + p.getText("ice-thickness") + " m (particle diameter " +
                          std::to_string(d) + " m) over 'domain-width' x 'upstream-length' (" +
                          std::to_string(m_domain.width) + " x " + std::to_string(sheetLength) + " m)");

  btx::IceWorldConfig wc;
  // (scene.ini lists every key, so a rerun or resume sets dt-fraction too: only a changed one conflicts)
  if (p.getReal("dt") > 0 && p.getReal("dt-fraction") != ice::kStableStepFraction)
    throw ParameterError("parameter 'dt-fraction' = " + formatShortest(p.getReal("dt-fraction")) +
                         " applies to the derived step only, but 'dt' = " + formatShortest(p.getReal("dt")) +
                         " s is given: set one of them");
  wc.timeStep = p.getReal("dt") > 0 ? p.getReal("dt") : 1e-5;  // a derived dt is set once the sheet exists
  wc.particles.gravity = {0, 0, -water.gravity};
  wc.particles.water.enabled = true;
  wc.particles.water.density = water.density;
  const double speed = p.getReal("ice-speed");
  wc.particles.water.current = {speed, 0, 0};  // the ice drifts with the water
  wc.particles.water.dragCoefficient = p.getReal("water-drag-coefficient");
  wc.particles.restitutionModel = readRestitutionModel(p);
  // the sheet's lattice rows sit at origin.y + r + k rowPitch (+ rowPitch / 3 on odd layers): a box of
  // rows x rowPitch centred on the hull holds them and repeats them exactly
  const double originY = -0.5 * m_domain.width - r + rowPitch / 3.0;
  if (periodic) {
    wc.particles.periodic.periodicY = true;
    wc.particles.periodic.lower = {-1e6, -0.5 * m_domain.width};
    wc.particles.periodic.upper = {1e6, 0.5 * m_domain.width};
  }
  m_world = std::make_unique<btx::IceWorld>(wc);
  auto& ps = m_world->particles();
  if (periodic) {
    // the neighbour grid needs 3 cells (2 radii + skin each) across a periodic axis: checked here, before
    // any output, not at the first step
    const double skin = wc.particles.skin < 0.0 ? 0.1 * r : wc.particles.skin;  // ParticleSystem::prepare's choice
    const double cell = 2.0 * r + skin;
    if (m_domain.width < 3.0 * cell)
      throw ParameterError("parameter 'domain-width' = " + p.getText("domain-width") + " m (" +
                           formatShortest(m_domain.width) + " m in whole lattice rows) is too narrow for the periodic "
                           "box: at least 3 neighbour cells of " +
                           formatShortest(cell) + " m (2 radii + skin); allowed [" + formatShortest(3.0 * cell) +
                           ", inf)");
  }
  ice::Material iceMaterial = readMaterial(p, "ice", "ice");
  const BondChoice bond = chooseBonds(p, m_log);
  if (bond.macro) iceMaterial.youngsModulus = bond.elasticModulus;  // as in the calibration's beam
  m_hullMaterial = readMaterial(p, "hull", "hull");
  ps.setMaterial(0, iceMaterial);

  // hull: 6x6 mass with A_inf, linear hydrostatics, Morison drag, mooring; `lines` = false builds the
  // quasi-static lines whatever the model (the static shape is the same), for the equilibrium below
  auto hullDef = [&] {
    return m_floater ? floaterHullDef(*m_floater, &m_hullMaterial) : arcticSparHullDef(m_design, &m_hullMaterial);
  };
  auto addHullLoads = [&](btx::HullBody& hull, bool lines) {
    if (m_floater) {
      FloaterLoadOptions loads;
      loads.mooringModel = lines && mooringKind == "lumped-mass" ? mooring::MooringModel::LumpedMass
                                                                 : mooring::MooringModel::QuasiStaticCatenary;
      addFloaterLoads(hull, *m_floater, loads);
    } else {
      SparLoadOptions loads;
      loads.mooring = mooringKind == "spring"               ? SparMooring::Spring
                      : lines && mooringKind == "lumped-mass" ? SparMooring::LumpedMass
                                                              : SparMooring::Catenary;
      addArcticSparLoads(hull, m_design, m_coupled ? &*m_coupled : nullptr, loads);
    }
  };
  m_offset = chooseInitialOffset(p, wc, hullDef, addHullLoads);
  {
    btx::HullBodyDef def = hullDef();
    def.initialPosition = m_offset.position;
    m_hull = &btx::HullBody::create(*m_world, def);
    addHullLoads(*m_hull, true);  // the lines start in their static shape at the initial pose
  }
  const double x0 = m_offset.position(0);  // the domain moves with the hull's initial surge

  // the level-ice sheet, floating, upstream of the hull with its edge `ice-gap` from the waterline
  m_bonds = std::make_shared<ice::BondSystem>();
  ice::IceSheetSpec spec;
  spec.thickness = p.getReal("ice-thickness");
  spec.layers = int(p.getInteger("ice-layers"));
  spec.lengthX = sheetLength;
  spec.rows = m_domain.rows;
  spec.widthY = m_domain.width;
  spec.origin = {x0 - m_waterlineRadius - gap - m_domain.upstreamLength, originY};
  spec.bond.youngsModulus = bond.macro                             ? bond.type.youngsModulus
                            : p.getReal("bond-youngs-modulus") > 0 ? p.getReal("bond-youngs-modulus")
                                                                   : iceMaterial.youngsModulus;
  spec.bond.poissonRatio = iceMaterial.poissonRatio;
  spec.bond.tensileStrength = bond.macro ? bond.type.tensileStrength : p.getReal("bond-strength");
  spec.bond.shearStrength = bond.macro                             ? bond.type.shearStrength
                            : p.getReal("bond-shear-strength") > 0 ? p.getReal("bond-shear-strength")
                                                                   : spec.bond.tensileStrength;
  spec.bond.dampingRatio = p.getReal("bond-damping");
  m_sheet = ice::buildIceSheet(ps, *m_bonds, spec);
  ps.addInteraction(m_bonds);
  // drift: every particle starts at the ice speed (at rest with a ramp); the upstream columns are driven
  // by the feed
  ice::IceFeedConfig fc;
  fc.speed = speed;
  fc.rampTime = p.getReal("ice-ramp-time");
  auto& st = ps.store();
  for (std::size_t i = m_sheet.firstParticle; i < m_sheet.firstParticle + m_sheet.particleCount; ++i)
    st.velocity[i] = {fc.rampTime > 0.0 ? 0.0 : speed, 0, 0};
  fc.drivenColumns = int(p.getInteger("driven-rows"));
  fc.pushAlongXOnly = p.getText("feed-push") == "x";
  if (p.getText("feed-push") == "sheet")
    fc.beyond = {water.density * water.gravity, m_domain.characteristicLength, rowPitch};
  fc.insert = p.getText("feed") == "yes";
  fc.removeBeyondX = x0 + m_domain.downstreamLength;
  if (!periodic) fc.removeBeyondAbsY = 0.5 * m_domain.width + 2.0 * d;
  m_feed = std::make_shared<ice::IceFeed>(fc, m_bonds);
  m_feed->attachSheet(ps, m_sheet);
  ps.addInteraction(m_feed);
  if (channel) {
    // the channel the hull has cut: straight leading edge `ice-gap` ahead of the waterline, as wide as
    // the hull where the ice's top meets it, plus half a particle
    // (a mesh hull: the radius of its waterplane area's circle)
    const double hullHalfWidth = m_profile.stations().empty()
                                     ? m_waterlineRadius
                                     : m_profile.radiusAt(std::min(std::max(0.0, m_sheet.topZ), m_profile.top()));
    const double halfWidth = hullHalfWidth + gap + r;
    const double edge = x0 - m_waterlineRadius - gap;
    std::vector<std::uint8_t> cut(st.size(), 0);
    for (std::size_t i = 0; i < st.size(); ++i)
      cut[i] = std::abs(st.position[i].y()) < halfWidth && st.position[i].x() - r > edge;
    ps.removeParticles(cut);
  }
  // move the sheet along x so that its nearest sphere is exactly `ice-gap` from the hull surface
  // (the hcp edge is ragged, and the cone meets the ice above and below the waterline)
  const double clearance = btx::smallestClearance(st.position, st.radius, m_hull->body());
  // a shift dx along x changes the clearance by about dx sin(alpha), alpha the hull surface's angle from
  // the horizontal at the waterline (40 deg on the Arctic Spar's cone; 90 deg on a cylinder)
  const double shift =
      (clearance - p.getReal("ice-gap")) / (m_profile.stations().empty() ? 1.0 : waterlineSurfaceSine(m_profile));
  for (auto& x : st.position) x.x() += shift;
  m_feed->shiftBoundary(shift);
  m_initialParticles = st.size();
  // the time step: given, or a fixed fraction of the lattice's stability limit (its stiffest mode,
  // ice/lattice_stability.h); contacts, Bullet bodies and large spins are what the margin covers
  ice::LatticeStabilityOptions so;
  so.includeContacts = false;  // none at set-up: every touching pair is bonded
  const ice::LatticeStability limit = ice::latticeStabilityLimit(ps, *m_bonds, so);
  m_stabilityLimit = limit.dampedCriticalStep;
  if (p.getReal("dt") <= 0) {
    // at most the fraction of the limit, and a whole number of steps per output interval, so that
    // samples (and a duration that is a multiple of the interval) fall on exact step counts
    const double most = p.getReal("dt-fraction") * m_stabilityLimit;
    m_world->setTimeStep(m_outputInterval / std::ceil(m_outputInterval / most * (1.0 - 1e-12)));
  }
  const double dt = m_world->config().timeStep;
  // a given dt against the computed limit: the undamped lattice blows up at 1.0 of it (docs/bonds.md)
  if (p.getReal("dt") > 0) {
    checkLatticeTimeStep(dt, m_stabilityLimit, m_log);
  } else if (p.getReal("dt-fraction") > ice::kStableStepFraction && m_log) {
    *m_log << "warning: parameter 'dt-fraction' = " << p.getReal("dt-fraction") << " is above the advised "
           << ice::kStableStepFraction << " of the bonded lattice's stability limit: contacts and fast spins have "
           << "little margin\n";
  }
  checkStepCount(m_duration, dt);
  if (m_duration < dt)
    throw ParameterError("parameter 'duration' = " + std::to_string(m_duration) + " s is shorter than one time step dt = " +
                         std::to_string(dt) + " s: allowed [dt, inf)");
  m_initialBonds = m_bonds->intactCount();

  std::ostringstream note;
  note.precision(6);
  auto derived = [&](const std::string& key, double value, const std::string& comment) {
    std::ostringstream line;
    line.precision(17);
    line << key << " = " << value << "  # " << comment;
    m_derived.push_back(line.str());
  };
  m_derived.clear();
  derived("characteristic-length", m_domain.characteristicLength,
          "l = (E h^3 / (12 (1 - nu^2) rho_w g))^(1/4) [m]");
  derived("particle-diameter", m_domain.diameter, "D, from ice-thickness and ice-layers (Eq. 8) [m]");
  derived("domain-width", m_domain.width, std::to_string(m_domain.rows) + " lattice rows [m]");
  derived("upstream-length", m_domain.upstreamLength, "feed boundary upstream of the waterline [m]");
  derived("downstream-length", m_domain.downstreamLength, "removal line behind the hull axis at its initial surge [m]");
  for (const auto& line : m_offset.notes) m_derived.push_back(line);
  derived("feed-boundary-x", m_feed->boundaryX(), "new columns enter here [m]");
  derived("dt", dt, p.getReal("dt") > 0 ? "given [s]"
                                        : "<= dt-fraction x the lattice's stability limit, output-interval / whole number [s]");
  derived("stability-limit", m_stabilityLimit, "2 / omega_max of the bonded lattice (with bond damping: damped) [s]");
  derived("bond-youngs-modulus", spec.bond.youngsModulus, "[Pa]");
  derived("bond-strength", spec.bond.tensileStrength, "[Pa]");
  derived("bond-shear-strength", spec.bond.shearStrength, "[Pa]");

  if (m_log) {
    *m_log << "spar-ice: " << m_initialParticles << " ice particles (D = " << d << " m, " << spec.layers
           << " layers), " << m_initialBonds << " bonds; " << (channel ? "sheet with the hull's channel" : "sheet upstream")
           << "; hull " << (m_floater ? "'" + m_floater->definition.name + "'" : std::string("(design)"))
           << ", waterline radius " << m_waterlineRadius << " m, mass " << m_hullMass << " kg; mooring "
           << (m_floater && m_floater->definition.mooring != FloaterMooring::MoorDyn ? "of the floater file" : mooringKind) << "\n"
           << "  domain: width " << m_domain.width << " m (" << (periodic ? "periodic" : "free edges")
           << "), upstream " << m_domain.upstreamLength << " m, removal " << m_domain.downstreamLength
           << " m behind the hull axis; l = " << m_domain.characteristicLength << " m; feed "
           << (fc.insert ? "on" : "off") << " (" << m_feed->columnSize() << " particles per column)\n"
           << "  sheet: z " << m_sheet.bottomZ << " .. " << m_sheet.topZ << " m (floating), leading edge "
           << p.getReal("ice-gap") << " m from the hull\n";
    *m_log << "  dt = " << dt << " s (" << (p.getReal("dt") > 0 ? "given" : "derived") << "); the bonded lattice's "
           << "stability limit is " << m_stabilityLimit << " s (" << limit.iterations << " Lanczos steps)\n";
    if (dt > m_stabilityLimit)
      *m_log << "warning: dt = " << dt << " s exceeds the bonded lattice's stability limit " << m_stabilityLimit
             << " s: the run will blow up\n";
  }
  adviseTimeStep(*m_world, speed + 1.0, ctx);
}

void SparIceScene::openOutputs(const RunContext& ctx, bool append) {
  std::vector<std::string> cols = {"time_s",       "ice_Fx_N",     "ice_Fy_N",      "ice_Fz_N",         "ice_Mx_Nm",
                                   "ice_My_Nm",    "ice_Mz_Nm",    "surge_m",       "sway_m",           "heave_m",
                                   "roll_deg",     "pitch_deg",    "yaw_deg",       "broken_bonds",     "intact_bonds",
                                   "hull_contacts", "active_particles", "fed_particles", "removed_particles",
                                   "removed_mass_kg", "boundary_broken_bonds"};
  for (const auto& c : m_hull->loadColumns()) cols.push_back(c);
  // the outputs' size before the first row: the time series (about 16 B a value), the snapshots (103 B a
  // particle, 30 B a bond, 50 kB of hull and lines: docs/visualisation.md), the checkpoints (about 1 kB a
  // particle, two files at a time)
  {
    const double rows = m_duration / m_outputInterval + 1.0;
    const double particles = double(m_world->particles().store().size());
    double bytes = rows * double(cols.size()) * 16.0;
    if (ctx.vtkEvery > 0) {
      const double bonds = m_vtkOptions.bondLines ? double(m_bonds->intactCount()) : 0.0;
      bytes += (rows / ctx.vtkEvery + 1.0) * ((particles * 103.0 + bonds * 30.0) / m_vtkOptions.stride + 5e4);
    }
    if (ctx.checkpointEvery > 0) bytes += 2.0 * particles * 1000.0;
    std::ostringstream what;
    what << "the outputs of 'duration' = " << m_duration << " s every 'output-interval' = " << m_outputInterval << " s"
         << (ctx.vtkEvery > 0 ? " with --vtk-every " + std::to_string(ctx.vtkEvery) : std::string());
    checkDiskEstimate(m_outDir, bytes, what.str());
  }
  m_csv.emplace(m_outDir / "timeseries.csv", cols, append);
  m_broken.emplace(m_outDir / "broken_bonds.csv", append, m_brokenWritten);
  m_vtkEvery = ctx.vtkEvery;
  if (m_vtkEvery > 0) {
    m_vtk.emplace(m_outDir, m_vtkOptions);
    if (append) m_vtk->restore(m_vtkTimes);
  }
  if (!append) {
    std::ofstream ini(m_outDir / "scene.ini", std::ios::app);
    ini << "\n# derived by the scene (not parameters; recomputed from the ones above)\n";
    for (const auto& line : m_derived) ini << "# derived: " << line << "\n";
  }
}

void SparIceScene::record(long stepsInInterval) {
  if (stepsInInterval > 0) {
    m_iceMean = m_iceSum / double(stepsInInterval);
    m_iceAll += m_iceSum;
    m_stepsSummed += stepsInInterval;
    m_iceMax = m_iceMax.cwiseMax(m_iceMean);
  }
  m_iceSum.setZero();
  const hydro::HullState& hs = m_hull->state();
  const auto& st = m_world->particles().store();
  m_row.assign({m_world->time(), m_iceMean(0), m_iceMean(1), m_iceMean(2), m_iceMean(3), m_iceMean(4), m_iceMean(5),
                hs.position(0), hs.position(1), hs.position(2), hs.position(3) * 180 / M_PI,
                hs.position(4) * 180 / M_PI, hs.position(5) * 180 / M_PI, double(m_bonds->brokenCount()),
                double(m_bonds->intactCount()), double(m_world->iceContactCount(m_hull->body())), double(st.size()),
                double(m_feed->fedParticles()), double(m_feed->removedParticles()), m_feed->removedMass(),
                double(countBoundaryBreaks())});
  m_loadValues.clear();
  m_hull->loadValues(m_loadValues);
  m_row.insert(m_row.end(), m_loadValues.begin(), m_loadValues.end());
  m_csv->row(m_row);
  m_broken->write(*m_bonds);
  m_brokenWritten = m_broken->rows();
  if (m_vtk && m_samples % m_vtkEvery == 0)
    m_vtk->write(m_world->time(), {&st, m_bonds.get(), &m_hull->body(), m_hull->findLoad<mooring::MooringSystem>()});
  ++m_samples;
}

// The lattice's stability limit at this state, with the ice-ice contacts touching now and without them
// (docs/paper_study.md, "Time step"). One step first, so that the contacts are those of a force pass.
void SparIceScene::reportStability(std::ostream& out) {
  m_world->step();
  const auto& ps = m_world->particles();
  ice::LatticeStabilityOptions o;
  o.includeContacts = false;
  const ice::LatticeStability bonds = ice::latticeStabilityLimit(ps, *m_bonds, o);
  o.includeContacts = true;
  const ice::LatticeStability all = ice::latticeStabilityLimit(ps, *m_bonds, o);
  const double dt = m_world->config().timeStep;
  out << std::setprecision(6) << "spar-ice at t = " << m_world->time() << " s: " << ps.store().size() << " particles, "
      << bonds.bonds << " intact bonds, " << all.contacts << " ice-ice contacts; dt = " << dt << " s\n"
      << "  bonds only:        limit " << bonds.dampedCriticalStep << " s (lambda_max " << bonds.lambdaMax
      << " 1/s^2, " << bonds.iterations << " Lanczos steps): dt = " << dt / bonds.dampedCriticalStep << " of it\n"
      << "  bonds + contacts:  limit " << all.dampedCriticalStep << " s (lambda_max " << all.lambdaMax << " 1/s^2, "
      << all.iterations << " Lanczos steps): dt = " << dt / all.dampedCriticalStep << " of it\n"
      << "  (ice-hull contacts are not in K: Bullet-body contacts are outside the lattice operator)\n";
}

std::string SparIceScene::progressText() const {
  std::ostringstream s;
  s << m_world->particles().store().size() << " particles, broken bonds " << m_bonds->brokenCount() << ", ice Fx "
    << std::setprecision(4) << m_iceMean(0) / 1e6 << " MN";
  return s.str();
}

void SparIceScene::writeSummary(const RunContext&, bool complete) {
  const hydro::Vector6d meanIce = m_iceAll / double(std::max<std::int64_t>(1, m_stepsSummed));
  SummaryWriter sum(m_outDir / "summary.ini", "IceBond spar-ice scene results");
  sum.add("complete", complete ? "true" : "false",
          complete ? "the run reached its duration" : "the run stopped early: values cover the simulated time below");
  sum.add("simulated_s", m_world->time());
  sum.add("ice_particles_initial", double(m_initialParticles));
  sum.add("active_particles", double(m_world->particles().store().size()));
  sum.add("fed_particles", double(m_feed->fedParticles()));
  sum.add("removed_particles", double(m_feed->removedParticles()));
  sum.add("removed_mass_kg", m_feed->removedMass());
  sum.add("bonds_initial", double(m_initialBonds));
  sum.add("broken_bonds", double(m_bonds->brokenCount()));
  sum.add("boundary_broken_bonds", double(countBoundaryBreaks()),
          "of them within (driven-rows + 2) D of the feed boundary: breaks of the pushing boundary, not of the ice "
          "against the hull");
  sum.add("domain_width_m", m_domain.width);
  sum.add("upstream_length_m", m_domain.upstreamLength);
  sum.add("downstream_length_m", m_domain.downstreamLength);
  sum.add("characteristic_length_m", m_domain.characteristicLength);
  sum.add("mean_ice_Fx_N", meanIce(0), "over the whole run");
  sum.add("mean_ice_Fz_N", meanIce(2));
  sum.add("max_ice_Fx_N", m_stepsSummed > 0 ? m_iceMax(0) : 0.0, "largest output-interval mean");
  sum.add("max_ice_Fz_N", m_stepsSummed > 0 ? m_iceMax(2) : 0.0);
  sum.add("final_surge_m", m_hull->state().position(0));
  sum.add("initial_offset", m_offset.mode, m_offset.mode == "rest" ? "the hull started at rest" : "from " + m_offset.source);
  for (const auto& [key, value] : m_offset.summary) {
    std::string k = key;
    std::replace(k.begin(), k.end(), '-', '_');
    sum.add(k, value);
  }
  // the window statistics of every reported quantity, from the time series as written
  flushOutputs();
  if (m_samples > 1) writeWindowStatistics(sum, windowStatistics(m_outDir / "timeseries.csv", sparIceStatisticsColumns()));
  if (m_log && complete)
    *m_log << "spar-ice: " << m_bonds->brokenCount() << " bonds broke; mean ice Fx " << meanIce(0) / 1e6 << " MN, max "
           << m_iceMax(0) / 1e6 << " MN; outputs in " << m_outDir.string() << "\n";
}

void SparIceScene::saveState(StateWriter& out) const {
  out.tag("spar-ice");
  out.write(m_world->config().timeStep);
  m_world->saveState(out);
  out.write(m_iceSum);
  out.write(m_iceMean);
  out.write(m_iceMax);
  out.write(m_iceAll);
  out.write(m_samples);
  out.write(m_stepsSummed);
  out.write(m_brokenWritten);
  out.writeVector(m_vtk ? m_vtk->times() : std::vector<double>{});
}

void SparIceScene::loadState(StateReader& in) {
  in.expectTag("spar-ice");
  const double dt = in.read<double>();
  if (dt != m_world->config().timeStep)
    throw CheckpointError("checkpoint's time step " + std::to_string(dt) + " s differs from the rebuilt scene's " +
                          std::to_string(m_world->config().timeStep) + " s");
  m_world->loadState(in);
  in.read(m_iceSum);
  in.read(m_iceMean);
  in.read(m_iceMax);
  in.read(m_iceAll);
  in.read(m_samples);
  in.read(m_stepsSummed);
  in.read(m_brokenWritten);
  in.readVector(m_vtkTimes);
}

int runSparIce(const RunContext& ctx) {
  SparIceScene scene;
  return runSteppedScene(scene, ctx);
}

const SceneRegistrar kSparIce(SceneDefinition{
    "spar-ice", "level ice drifting against the moored Arctic Spar (bonds, hull, mooring in one loop)", declareSparIce,
    runSparIce, [] { return std::unique_ptr<SteppedScene>(new SparIceScene()); }, /*writesVtk=*/true});

// `icebond bench spar-ice [--steps S] [--threads T]`: the default paper domain (h = 2 m, v = 0.5 m/s,
// feed on, catenary mooring) from the first ice contact on: steps until ice touches the hull (not
// timed), then S timed steps. Prints the phase split and sim_seconds_per_wall_hour last.
int runSparIceBench(const BenchArgs& a) {
  std::ostream& log = a.log ? *a.log : std::cout;
  Parameters p;
  declareSparIce(p);
  p.validateAll();
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() / "icebond_bench_spar_ice";
  RunContext ctx{p, tmp, 0, a.threads, true, nullptr, 0.0, "spar-ice"};
  SparIceScene scene;
  scene.build(ctx);
  long warm = 0;
  while (scene.world().iceContactCount(scene.hull().body()) == 0 && warm < 200000) {
    scene.step();
    ++warm;
  }
  const auto before = scene.world().timings();
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < a.steps; ++k) scene.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  scene.checkHealth();
  const double simulated = double(a.steps) * scene.timeStep();
  const std::size_t n = scene.world().particles().store().size();
  const auto& t = scene.world().timings();
  log << "spar-ice bench: " << n << " particles, " << scene.world().iceContactCount(scene.hull().body())
      << " hull contacts, dt = " << scene.timeStep() << " s; " << warm << " warm-up steps to the first contact, "
      << a.steps << " timed steps in " << wall << " s\nphases:";
  for (int ph = 0; ph < btx::PhaseTimings::Count; ++ph)
    log << " " << btx::PhaseTimings::name(ph) << "=" << std::setprecision(3) << t.seconds[ph] - before.seconds[ph] << "s";
  const double perHour = 3600.0 * simulated / wall;
  log << std::setprecision(6) << "\nparticle_steps_per_s=" << double(n) * double(a.steps) / wall
      << "\nprojected wall time of 300 s at this particle count: " << 300.0 / perHour << " h"
      << "\nsim_seconds_per_wall_hour=" << perHour << "\n";
  return 0;
}

const SceneRegistrar kSparIceBench(BenchDefinition{
    "spar-ice", "the default spar-ice paper domain from the first ice contact (prints sim_seconds_per_wall_hour)",
    runSparIceBench});

}  // namespace
}  // namespace icebond::scenes
