#include "scenes/free_decay_scene.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "bullet_ext/hull_body.h"
#include "bullet_ext/ice_world.h"
#include "hydro/dof_names.h"
#include "hydro/morison_drag.h"
#include "hydro/radiation_memory.h"
#include "hydro/simple_loads.h"
#include "hydro/wamit_reader.h"
#include "mooring/arctic_spar_mooring.h"
#include "floater/floater.h"
#include "runtime/output.h"
#include "runtime/scene_common.h"
#include "runtime/stepped_scene.h"

namespace icebond::scenes {

namespace {
using hydro::kDofNames;
// Jang & Kim 2021, Table 2 (sway and roll by symmetry)
const double kPaperPeriod[6] = {272.3, 272.3, 24.7, 39.0, 39.0, 0.0};
}  // namespace

int dofIndex(const std::string& name) {
  for (int k = 0; k < 6; ++k)
    if (name == kDofNames[k]) return k;
  throw ParameterError("parameter 'dof' = '" + name + "' is not one of surge, sway, heave, roll, pitch, yaw");
}

const char* dofName(int dof) { return dof >= 0 && dof < 6 ? kDofNames[dof] : "?"; }

void FreeDecayScene::prepare(const FreeDecaySetup& s, std::ostream* log) {
  m_setup = s;
  requireRange("dof index", s.dof, 0, true, 5, true);
  requireRange("offset", s.offset, -50.0, true, 50.0, true);
  requireRange("dt", s.timeStep, 1e-5, true, 1.0, true);
  requireRange("sample-interval", s.sampleInterval, s.timeStep, true, 100.0, true);
  requireRange("duration", s.duration, 0.0, true, 1e6, true);
  FreeDecayResult& r = m_result;
  btx::IceWorldConfig wc;
  wc.timeStep = s.timeStep;
  const ice::Material steel = ice::defaultSteel();
  if (!s.floaterFile.empty()) {
    // a floater definition: the same path for every platform (floater/floater.h)
    const FloaterModel model = prepareFloater(readFloaterFile(s.floaterFile));
    model.requireStaticStability("free-decay (a decay about a stable rest)");
    if (log) *log << model.report();
    const FloaterDefinition& fd = model.definition;
    r.floaterName = fd.name;
    r.mass = fd.mass.mass;
    r.centreOfGravityZ = fd.mass.centreOfGravity.z();
    r.mooringSurgeStiffness = model.mooringStiffness(0, 0);
    r.mooringVerticalLoad = model.mooringVerticalLoad;
    // with the other DOFs locked the DOF oscillates alone: its own period, not the coupled mode's
    r.predictedPeriod = s.singleDof ? model.singleDofPeriods[s.dof] : model.naturalPeriods[s.dof];
    // a published period is the free system's: a locked decay is not compared with it
    r.paperPeriod = s.singleDof ? 0.0 : fd.referencePeriods[s.dof];
    r.paperSource = fd.referenceSource;
    if (s.mooring == SparMooring::Spring && fd.mooring == FloaterMooring::MoorDyn)
      throw ParameterError("parameter 'mooring' = spring is the built-in design's stand-in; the floater '" + fd.name +
                           "' has a MoorDyn mooring: use catenary or lumped-mass");
    if (fd.mooring != FloaterMooring::MoorDyn && s.mooringChosen)
      throw ParameterError("parameter 'mooring' chooses the line model of a MoorDyn mooring; the floater '" + fd.name +
                           "' has " + (fd.mooring == FloaterMooring::Stiffness ? "a 6x6 stiffness" : "no mooring"));
    r.mooringDescription = fd.mooring == FloaterMooring::MoorDyn
                               ? std::string("MoorDyn file, ") + (s.mooring == SparMooring::LumpedMass ? "lumped-mass" : "catenary") + " lines"
                           : fd.mooring == FloaterMooring::Stiffness ? "6x6 stiffness of the floater file"
                                                                     : "none";
    r.duration = s.duration > 0 ? s.duration : 8.0 * r.predictedPeriod;
    r.shortestPeriod = s.singleDof ? r.predictedPeriod
                                   : *std::min_element(model.naturalPeriods.begin(), model.naturalPeriods.end());
    wc.particles.gravity = Eigen::Vector3d(0, 0, -fd.water.gravity);
    m_world = std::make_unique<btx::IceWorld>(wc);
    btx::HullBodyDef def = floaterHullDef(model, &steel);
    if (s.singleDof) def.locks = hydro::DofLocks::freeOnly({s.dof});
    def.initialPosition(s.dof) = s.dof < 3 ? s.offset : s.offset * M_PI / 180.0;
    m_hull = &btx::HullBody::create(*m_world, def);
    FloaterLoadOptions lo;
    lo.nonlinearHydrostatics = s.nonlinearHydrostatics;
    lo.mooringModel = s.mooring == SparMooring::LumpedMass ? mooring::MooringModel::LumpedMass
                                                           : mooring::MooringModel::QuasiStaticCatenary;
    lo.mooringSettle = s.mooringSettle;
    lo.radiationSampleInterval = s.radiationSampleInterval;
    lo.radiationMemory = s.radiationMemory;
    addFloaterLoads(*m_hull, model, lo);
  } else {
    std::optional<CoupledArcticSparDesign> coupled;
    if (s.mooring == SparMooring::Spring) {
      r.design = designArcticSpar(s.spar);
    } else {
      coupled = designArcticSparWithMooring(s.spar);
      r.design = coupled->hull;
    }
    r.mooringVerticalLoad = r.design.inputs.mooringVerticalLoad;
    const ArcticSparDesign& d = r.design;
    r.floaterName = "Arctic Spar (design)";
    r.mooringDescription = s.mooring == SparMooring::Spring     ? "spring (stand-in)"
                           : s.mooring == SparMooring::Catenary ? "catenary"
                                                                : "lumped-mass";
    r.mass = d.mass;
    r.centreOfGravityZ = d.zG;
    r.mooringSurgeStiffness = d.springStiffness;
    const hydro::WaterProperties& water = s.spar.water;
    const double predicted[6] = {d.surgePeriod, d.surgePeriod, d.heavePeriod,
                                 d.pitchPeriod, d.pitchPeriod, d.yawPeriod};
    r.predictedPeriod = predicted[s.dof];
    r.paperPeriod = kPaperPeriod[s.dof];
    r.paperSource = "Jang & Kim 2021, Table 2";
    r.duration = s.duration > 0 ? s.duration : 8.0 * r.predictedPeriod;
    r.shortestPeriod = *std::min_element(predicted, predicted + 6);

    wc.particles.gravity = Eigen::Vector3d(0, 0, -water.gravity);
    m_world = std::make_unique<btx::IceWorld>(wc);
    btx::HullBodyDef def = arcticSparHullDef(d, &steel);
    if (s.singleDof) def.locks = hydro::DofLocks::freeOnly({s.dof});
    def.initialPosition(s.dof) = s.dof < 3 ? s.offset : s.offset * M_PI / 180.0;

    // hydrodynamic coefficients: WAMIT files or the strip-theory estimate of the design
    std::optional<hydro::WamitRadiation> wamit;
    hydro::Matrix6d stiffness = d.hydrostaticStiffness;
    if (!s.wamitRoot.empty()) {
      hydro::WamitScaling sc;
      sc.density = water.density;
      sc.gravity = water.gravity;
      sc.length = s.wamitLength;
      try {
        wamit = hydro::readWamitRadiation(s.wamitRoot + ".1", sc);
        if (!wamit->hasInfinite)
          throw ParameterError("parameter 'wamit': " + s.wamitRoot + ".1 has no PER = 0 (A_inf) rows");
        def.addedMassInfinite = wamit->addedMassInfinite;
        stiffness = hydro::readWamitHydrostatics(s.wamitRoot + ".hst", sc);
      } catch (const hydro::WamitFormatError& e) {
        throw ParameterError("parameter 'wamit' = '" + s.wamitRoot + "': " + e.what());
      }
    }
    m_hull = &btx::HullBody::create(*m_world, def);
    SparLoadOptions lo;
    lo.nonlinearHydrostatics = s.nonlinearHydrostatics;
    lo.hydrostaticStiffness = &stiffness;
    lo.dragCoefficient = s.dragCoefficient;
    lo.keelDragCoefficient = s.keelDragCoefficient;
    lo.mooring = s.mooring;
    lo.mooringSettle = s.mooringSettle;
    lo.springStiffness = s.springStiffness;
    lo.yawStiffness = s.yawStiffness;
    addArcticSparLoads(*m_hull, d, coupled ? &*coupled : nullptr, lo);
    if (wamit) {
      m_hull->addLoad(std::make_unique<hydro::RadiationMemory>(hydro::RetardationFunction::fromDamping(
          wamit->frequencies, wamit->damping, s.radiationSampleInterval, s.radiationMemory)));
    }
  }
  requireStepsFor(r.duration, s.timeStep);
  // dt against the shortest natural period of the linear model: advised 100 steps a period, refused
  // below 10 (the symplectic step then distorts the period and the damping it is run to measure)
  if (std::isfinite(r.shortestPeriod) && r.shortestPeriod > 0) {
    const double advice = r.shortestPeriod / 100.0;
    if (s.timeStep > 10.0 * advice)
      throw ParameterError("parameter 'dt' = " + std::to_string(s.timeStep) + " s is too large: the shortest natural "
                           "period of the model is " + std::to_string(r.shortestPeriod) + " s (fewer than 10 steps); "
                           "use dt <= " + std::to_string(advice) + " s");
    if (s.timeStep > advice && log)
      *log << "warning: 'dt' = " << s.timeStep << " s resolves the shortest natural period (" << r.shortestPeriod
           << " s) with " << r.shortestPeriod / s.timeStep << " steps (advice: dt <= " << advice << " s)\n";
  }

  m_toOut = s.dof < 3 ? 1.0 : 180.0 / M_PI;
}

void FreeDecayScene::openCsv(const std::filesystem::path& file, bool append) {
  std::vector<std::string> cols = {"time_s",   "surge_m",   "sway_m", "heave_m",
                                   "roll_deg", "pitch_deg", "yaw_deg"};
  for (auto& c : m_hull->loadColumns()) cols.push_back(c);
  m_csvPath = file;
  m_csv.emplace(file, cols, append);
  m_row.reserve(cols.size());
}

void FreeDecayScene::checkHealth() const {
  const hydro::HullState& st = m_hull->state();
  // a hull that went non-finite (a statically unstable floater capsizes) ends the run here: the rows so
  // far stay, and no summary claims a period or damping measured from it
  if (!st.position.allFinite() || !st.velocity.allFinite()) {
    std::ostringstream m;
    m << "free-decay: the hull's state is not finite at t = " << st.time << " s (last finite sample at t = "
      << (m_times.empty() ? 0.0 : m_times.back()) << " s); no period or damping ratio is measured. A floater that is "
      << "statically unstable capsizes: `icebond floater check` prints its static restoring and GM";
    throw std::runtime_error(m.str());
  }
}

void FreeDecayScene::record(long) {
  const hydro::HullState& st = m_hull->state();
  m_row.clear();
  m_row.push_back(st.time);
  for (int i = 0; i < 6; ++i) m_row.push_back(i < 3 ? st.position(i) : st.position(i) * 180.0 / M_PI);
  m_hull->loadValues(m_row);
  if (m_csv) m_csv->row(m_row);
  m_times.push_back(st.time);
  m_signal.push_back(st.position(m_setup.dof) * m_toOut);
}

const FreeDecayResult& FreeDecayScene::finish() {
  m_result.samples = long(m_times.size());
  m_result.simulated = m_times.empty() ? 0.0 : m_times.back();
  m_result.estimate = hydro::estimateDecay(m_times, m_signal, 0.0);
  return m_result;
}

void FreeDecayScene::saveState(StateWriter& out) const {
  out.tag("free-decay");
  out.write(m_setup.timeStep);
  m_world->saveState(out);
  out.writeVector(m_times);
  out.writeVector(m_signal);
}

void FreeDecayScene::loadState(StateReader& in) {
  in.expectTag("free-decay");
  const double dt = in.read<double>();
  if (dt != m_setup.timeStep)
    throw CheckpointError("checkpoint's time step " + std::to_string(dt) + " s differs from the rebuilt scene's " +
                          std::to_string(m_setup.timeStep) + " s");
  m_world->loadState(in);
  in.readVector(m_times);
  in.readVector(m_signal);
}

FreeDecayResult runFreeDecay(const FreeDecaySetup& s, const std::string& csvPath, std::ostream* log,
                             bool quiet) {
  FreeDecayScene scene;
  scene.prepare(s, log);
  if (!csvPath.empty()) scene.openCsv(csvPath, false);
  stepThrough(scene, log, quiet, "free-decay");
  return scene.finish();
}

namespace {

// keys of the built-in design calculation and the legacy WAMIT input: only with floater=design
const char* kDesignKeys[] = {"draft", "hull-diameter", "cone-angle", "mooring-vertical-load", "fairlead-z",
                             "pitch-gyradius", "yaw-gyradius", "surge-period", "pitch-period",
                             "added-mass-coefficient", "keel-added-mass-coefficient", "water-density", "gravity",
                             "spring-stiffness", "yaw-stiffness", "wamit", "wamit-ulen", "drag-coefficient",
                             "keel-drag-coefficient"};

void declareFreeDecay(Parameters& p) {
  const ArcticSparInputs a;
  const FreeDecaySetup f;
  p.text("floater", "arctic-spar",
         "floater definition file (docs/floaters.md); arctic-spar: the shipped reference Arctic Spar; design: the "
         "built-in design calculation with the design keys below");
  p.text("dof", "heave", "degree of freedom given the initial offset", {kDofNames.begin(), kDofNames.end()});
  p.real("offset", f.offset, "m or deg",
         "initial offset in that DOF (m for surge/sway/heave, deg for roll/pitch/yaw)", -50.0, 50.0);
  p.real("duration", f.duration, "s", "simulated time (0: 8 predicted periods of the DOF)", 0.0, 1e6);
  p.real("dt", f.timeStep, "s", "hull integration step", 1e-5, 1.0);
  p.real("sample-interval", f.sampleInterval, "s", "output and analysis sampling interval", 1e-5, 100.0);
  p.text("hydrostatics", "linear", "linear restoring matrix, or exact submerged volume at the pose",
         {"linear", "nonlinear"});
  p.text("free-dofs", "all", "all six DOFs free, or only the offset DOF", {"all", "single"});
  p.real("drag-coefficient", f.dragCoefficient, "-", "Morison drag coefficient of the hull strips", 0.0,
         10.0);
  p.real("keel-drag-coefficient", f.keelDragCoefficient, "-", "axial drag coefficient of the keel disc", 0.0,
         20.0);
  p.real("spring-stiffness", 0.0, "N/m",
         "stand-in mooring horizontal stiffness at the fairlead (0: designed for surge-period)", 0.0, 1e10);
  p.real("yaw-stiffness", 0.0, "N m/rad", "stand-in mooring yaw stiffness (0: designed, k R^2)", 0.0, 1e14);
  p.text("mooring", "catenary",
         "stand-in spring + vertical pull (spring), or the 14-line system as quasi-static catenaries "
         "(catenary) or "
         "lumped-mass lines (lumped-mass), designed together with the hull",
         {"spring", "catenary", "lumped-mass"});
  p.real("mooring-settle", f.mooringSettle, "s", "lumped-mass lines relax this long at the offset pose first",
         0.0, 1e4);
  p.text("wamit", "",
         "WAMIT root path: ROOT.1 (A_inf, B for radiation memory) and ROOT.hst replace strip theory");
  p.positive("wamit-ulen", f.wamitLength, "m", "WAMIT length scale ULEN");
  p.real("radiation-sample-interval", f.radiationSampleInterval, "s", "radiation memory sampling interval",
         1e-4, 10.0);
  p.real("radiation-memory", f.radiationMemory, "s", "radiation memory length", 0.1, 1e4);
  // the spar design inputs (DESIGN.md section 6)
  p.real("draft", a.draft, "m", "keel depth below still water", 1.0, 319.0);
  p.real("hull-diameter", a.hullDiameter, "m", "lower cylinder diameter", 1.0, 500.0);
  p.real("cone-angle", a.coneAngleDeg, "deg", "ice cone surface angle from the horizontal", 5.0, 85.0);
  p.real("mooring-vertical-load", a.mooringVerticalLoad, "N", "mooring pull on the hull at rest (downwards)",
         0.0, 1e10);
  p.real("fairlead-z", a.fairleadZ, "m", "fairlead level", -319.0, 0.0);
  p.real("pitch-gyradius", a.pitchRadiusOfGyration, "m", "pitch/roll radius of gyration about the CG", 1.0,
         500.0);
  p.real("yaw-gyradius", a.yawRadiusOfGyration, "m", "yaw radius of gyration", 1.0, 500.0);
  p.real("surge-period", a.targetSurgePeriod, "s", "design target surge period (sets the spring)", 10.0,
         5000.0);
  p.real("pitch-period", a.targetPitchPeriod, "s", "design target pitch period (sets KG)", 5.0, 500.0);
  p.real("added-mass-coefficient", a.addedMass.transverseCoefficient, "-", "strip-theory Ca", 0.0, 10.0);
  p.real("keel-added-mass-coefficient", a.addedMass.keelDiscCoefficient, "-",
         "multiplier on the keel disc A33 = rho D^3/3", 0.0, 10.0);
  p.real("water-density", a.water.density, "kg/m^3", "sea water density", 1.0, 2000.0);
  p.real("gravity", a.water.gravity, "m/s^2", "gravitational acceleration", 0.1, 100.0);
}

FreeDecaySetup setupFromParameters(const Parameters& p) {
  FreeDecaySetup s;
  const std::string floater = p.getText("floater");
  if (floater != "design") {
    s.floaterFile = resolveFloaterFile(floater).string();
    for (const char* k : kDesignKeys)
      if (p.given(k))
        throw ParameterError("parameter '" + std::string(k) + "' belongs to the built-in design (floater=design); "
                             "floater = '" + floater + "' defines the platform: set it in the floater file");
  }
  s.dof = dofIndex(p.getText("dof"));
  s.offset = p.getReal("offset");
  s.duration = p.getReal("duration");
  s.timeStep = p.getReal("dt");
  s.sampleInterval = p.getReal("sample-interval");
  s.nonlinearHydrostatics = p.getText("hydrostatics") == "nonlinear";
  s.singleDof = p.getText("free-dofs") == "single";
  s.dragCoefficient = p.getReal("drag-coefficient");
  s.keelDragCoefficient = p.getReal("keel-drag-coefficient");
  s.springStiffness = p.getReal("spring-stiffness");
  s.yawStiffness = p.getReal("yaw-stiffness");
  s.wamitRoot = p.getText("wamit");
  const std::string moor = p.getText("mooring");
  s.mooring = moor == "catenary"      ? SparMooring::Catenary
              : moor == "lumped-mass" ? SparMooring::LumpedMass
                                      : SparMooring::Spring;
  s.mooringChosen = p.given("mooring");
  s.mooringSettle = p.getReal("mooring-settle");
  s.wamitLength = p.getReal("wamit-ulen");
  s.radiationSampleInterval = p.getReal("radiation-sample-interval");
  s.radiationMemory = p.getReal("radiation-memory");
  s.spar.draft = p.getReal("draft");
  s.spar.hullDiameter = p.getReal("hull-diameter");
  s.spar.coneAngleDeg = p.getReal("cone-angle");
  s.spar.mooringVerticalLoad = p.getReal("mooring-vertical-load");
  s.spar.fairleadZ = p.getReal("fairlead-z");
  s.spar.pitchRadiusOfGyration = p.getReal("pitch-gyradius");
  s.spar.yawRadiusOfGyration = p.getReal("yaw-gyradius");
  s.spar.targetSurgePeriod = p.getReal("surge-period");
  s.spar.targetPitchPeriod = p.getReal("pitch-period");
  s.spar.addedMass.transverseCoefficient = p.getReal("added-mass-coefficient");
  s.spar.addedMass.keelDiscCoefficient = p.getReal("keel-added-mass-coefficient");
  s.spar.water.density = p.getReal("water-density");
  s.spar.water.gravity = p.getReal("gravity");
  return s;
}

}  // namespace

void FreeDecayScene::build(const RunContext& ctx) {
  m_outDir = ctx.outDir;
  m_csvPath = m_outDir / "timeseries.csv";  // known before the outputs open: a resume truncates it first
  prepare(setupFromParameters(ctx.params), ctx.log);
}

void FreeDecayScene::writeSummary(const RunContext& ctx, bool complete) {
  flushOutputs();
  const FreeDecaySetup& s = m_setup;
  const FreeDecayResult& r = finish();
  const char* name = dofName(s.dof);
  SummaryWriter sum(ctx.outDir / "summary.ini", "IceBond free-decay scene results (" + r.floaterName + ")");
  if (!complete) {
    // a run stopped early (signal, or a state gone non-finite) claims no measured value
    sum.add("complete", std::string("false"), "stopped before 'duration'; no period or damping ratio is claimed");
    sum.add("floater", r.floaterName);
    sum.add("dof", std::string(name));
    sum.add("duration_s", r.duration, "asked for");
    sum.add("simulated_s", r.simulated, "the last finite sample");
    return;
  }
  sum.add("floater", r.floaterName);
  if (!s.floaterFile.empty()) sum.add("floater_file", s.floaterFile);
  sum.add("dof", std::string(name));
  sum.add("offset", s.offset, s.dof < 3 ? "m" : "deg");
  const bool measured = r.estimate.valid();
  if (measured) {
    sum.add("period_s", r.estimate.period, "mean up-crossing interval");
    sum.add("damping_ratio", r.estimate.dampingRatio, "log decrement of successive positive peaks");
  } else {
    sum.add("period_s", std::string("not measured"), "fewer than 2 up-crossings");
    sum.add("damping_ratio", std::string("not measured"), "fewer than 2 up-crossings");
  }
  sum.add("crossings", double(r.estimate.crossings));
  sum.add("predicted_period_s", r.predictedPeriod,
          s.floaterFile.empty() ? "linear design model (arctic_spar.h)"
          : s.singleDof         ? "the DOF alone, the others locked: 2 pi sqrt((M + A) / K) (floater.h)"
                                : "coupled linear 6-DOF model (floater.h)");
  if (r.paperPeriod > 0) {
    sum.add("paper_period_s", r.paperPeriod, r.paperSource);
    if (measured) sum.add("difference_from_paper", r.estimate.period / r.paperPeriod - 1.0, "relative");
  }
  sum.add("duration_s", r.duration, "asked for");
  sum.add("simulated_s", r.simulated, "reached (less after SIGINT/SIGTERM)");
  sum.add("mass_kg", r.mass);
  sum.add("centre_of_gravity_z_m", r.centreOfGravityZ, "below still water when negative");
  sum.add("spring_stiffness_N_per_m", r.mooringSurgeStiffness, "stand-in k, or the mooring's K11");
  sum.add("mooring", r.mooringDescription);
  sum.add("mooring_vertical_load_N", r.mooringVerticalLoad);
  if (ctx.log && measured) {
    // own stream: the log's format flags may have been changed by earlier output
    std::ostringstream m;
    m.precision(6);
    if (s.floaterFile.empty()) m << r.design.report();
    m << "free-decay " << name << " (offset " << s.offset << (s.dof < 3 ? " m" : " deg") << ", "
      << (s.nonlinearHydrostatics ? "nonlinear" : "linear") << " hydrostatics, mooring "
      << r.mooringDescription << "): period " << r.estimate.period << " s, damping ratio "
      << r.estimate.dampingRatio << " | linear prediction " << r.predictedPeriod << " s";
    if (r.paperPeriod > 0)
      m << " | published (" << r.paperSource << ") " << r.paperPeriod << " s, difference "
        << 100.0 * (r.estimate.period / r.paperPeriod - 1.0) << " %";
    m << "\nwrote " << (ctx.outDir / "timeseries.csv").string() << ", summary.ini, scene.ini\n";
    *ctx.log << m.str();
  }
  if (!measured) {
    // the summary cannot report what the scene measures: say so and fail (the outputs stay)
    if (ctx.log)
      *ctx.log << "free-decay " << name << ": fewer than 2 up-crossings in " << r.duration
               << " s: no period or damping ratio measured; run longer (parameter 'duration', 0: 8 predicted periods "
               << "of " << r.predictedPeriod << " s); outputs in " << ctx.outDir.string() << "\n";
  }
}


namespace {

int runFreeDecayScene(const RunContext& ctx) {
  FreeDecayScene scene;
  return runSteppedScene(scene, ctx);
}

const SceneRegistrar kFreeDecay(SceneDefinition{
    "free-decay", "Arctic Spar free decay in one DOF: natural period and damping vs the paper",
    declareFreeDecay, runFreeDecayScene, [] { return std::unique_ptr<SteppedScene>(new FreeDecayScene()); }});

}  // namespace
}  // namespace icebond::scenes
