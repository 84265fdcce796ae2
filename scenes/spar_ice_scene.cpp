// Scene `spar-ice`: the main job. A bonded level-ice sheet drifts in +x against the moored
// reference Arctic Spar (Jang & Kim 2021 set-up, scaled down by default so it runs in minutes):
// ice particles with parallel bonds that break, Hertz–Mindlin contact with the hull's 40-degree
// cone, hull hydrostatics, drag and the 14-line mooring, all in one time loop.
//
// Outputs: timeseries.csv (ice wrench on the hull about the reference point, averaged over each
// output interval; hull motions; mooring top tensions; bond and contact counts), broken_bonds.csv,
// scene.ini, summary.ini (means and maxima), and with --vtk-every N particle snapshots.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "bullet_ext/hull_body.h"
#include "bullet_ext/shape_contact.h"
#include "ice/bond_system.h"
#include "ice/ice_sheet.h"
#include "scenes/arctic_spar.h"
#include "scenes/bond_output.h"
#include "scenes/output.h"
#include "scenes/scene_common.h"

namespace icebond::scenes {
namespace {

void declareSparIce(Parameters& p) {
  p.positive("ice-thickness", 2.0, "m", "level-ice thickness h (particle diameter from Eq. 8)");
  p.integer("ice-layers", 3, "close-packed layers through the thickness", 1, 10);
  p.positive("ice-speed", 0.5, "m/s", "drift speed along +x (the paper: 0.1, 0.3, 0.5)");
  p.positive("ice-length", 6.0, "m", "sheet length along x (upstream of the hull)");
  p.positive("ice-width", 40.0, "m", "sheet width along y (centred on the hull)");
  p.real("ice-gap", 0.02, "m", "initial clearance between the nearest ice particle and the hull", 0.0, 50.0);
  p.integer("driven-rows", 2, "upstream particle columns moved at the drift speed (the pushing boundary)", 1, 50);
  p.positive("bond-strength", 0.49e6, "Pa", "critical bond stress sigma_c (and tau_c unless bond-shear-strength)");
  p.real("bond-shear-strength", 0.0, "Pa", "critical bond shear stress tau_c (0: = bond-strength)", 0.0, 1e9);
  p.real("bond-damping", 0.0, "-", "viscous bond damping ratio", 0.0, 1.0);
  declareMaterial(p, "ice", ice::defaultIce());
  declareMaterial(p, "hull", ice::defaultSteel());
  p.positive("water-drag-coefficient", 0.5, "-", "drag coefficient of ice particles in water");
  p.text("mooring", "catenary", "14-line mooring: quasi-static catenary lines, lumped-mass lines, or the linear stand-in",
         {"catenary", "lumped-mass", "spring"});
  p.positive("dt", 2e-5, "s", "time step (the bonded lattice advises 2.4e-5 s for D = 0.76 m)");
  p.positive("duration", 1.5, "s", "simulated time");
  p.positive("output-interval", 0.01, "s", "time-series sample interval (ice loads averaged over it)");
  declareRestitutionModel(p);
}

int runSparIce(const RunContext& ctx) {
  const Parameters& p = ctx.params;
  std::ostream* log = ctx.log;
  // hull and mooring, designed together (scenes/arctic_spar.h)
  const std::string mooringKind = p.getText("mooring");
  ArcticSparInputs sparInputs;
  std::optional<CoupledArcticSparDesign> coupled;
  ArcticSparDesign design;
  if (mooringKind == "spring") {
    design = designArcticSpar(sparInputs);
  } else {
    coupled = designArcticSparWithMooring(sparInputs);
    design = coupled->hull;
  }
  const hydro::WaterProperties water = design.inputs.water;

  btx::IceWorldConfig wc;
  wc.timeStep = p.getReal("dt");
  wc.particles.gravity = {0, 0, -water.gravity};
  wc.particles.water.enabled = true;
  wc.particles.water.density = water.density;
  const double speed = p.getReal("ice-speed");
  wc.particles.water.current = {speed, 0, 0};  // the ice drifts with the water
  wc.particles.water.dragCoefficient = p.getReal("water-drag-coefficient");
  wc.particles.restitutionModel = readRestitutionModel(p);
  btx::IceWorld world(wc);
  auto& ps = world.particles();
  const ice::Material iceMaterial = readMaterial(p, "ice", "ice");
  const ice::Material hullMaterial = readMaterial(p, "hull", "hull");
  ps.setMaterial(0, iceMaterial);

  // hull: 6x6 mass with A_inf, linear hydrostatics, Morison drag, mooring
  btx::HullBody& hull = btx::HullBody::create(world, arcticSparHullDef(design, &hullMaterial));
  SparLoadOptions loads;
  loads.mooring = mooringKind == "catenary"      ? SparMooring::Catenary
                  : mooringKind == "lumped-mass" ? SparMooring::LumpedMass
                                                 : SparMooring::Spring;
  addArcticSparLoads(hull, design, coupled ? &*coupled : nullptr, loads);

  // the level-ice sheet, floating, upstream of the hull with its edge `ice-gap` from the waterline
  auto bonds = std::make_shared<ice::BondSystem>();
  ice::IceSheetSpec spec;
  spec.thickness = p.getReal("ice-thickness");
  spec.layers = int(p.getInteger("ice-layers"));
  spec.lengthX = p.getReal("ice-length");
  spec.widthY = p.getReal("ice-width");
  spec.origin = {-design.waterlineRadius - p.getReal("ice-gap") - spec.lengthX, -0.5 * spec.widthY};
  spec.bond.youngsModulus = iceMaterial.youngsModulus;
  spec.bond.poissonRatio = iceMaterial.poissonRatio;
  spec.bond.tensileStrength = p.getReal("bond-strength");
  spec.bond.shearStrength = p.getReal("bond-shear-strength") > 0 ? p.getReal("bond-shear-strength")
                                                                  : spec.bond.tensileStrength;
  spec.bond.dampingRatio = p.getReal("bond-damping");
  const ice::IceSheetInfo sheet = ice::buildIceSheet(ps, *bonds, spec);
  ps.addInteraction(bonds);
  // move the sheet along x so that its nearest sphere is exactly `ice-gap` from the hull surface
  // (the hcp edge is ragged, and the cone meets the ice above and below the waterline)
  auto& st = ps.store();
  {
    const auto& compound = static_cast<const btCompoundShape&>(*hull.body().getCollisionShape());
    double clearance = 1e300;
    for (std::size_t i = sheet.firstParticle; i < sheet.firstParticle + sheet.particleCount; ++i)
      for (int c = 0; c < compound.getNumChildShapes(); ++c) {
        const btx::SphereContact sc =
            btx::sphereVsShape(st.position[i], st.radius[i], *compound.getChildShape(c),
                               hull.body().getWorldTransform() * compound.getChildTransform(c));
        clearance = std::min(clearance, -sc.overlap);
      }
    // the surface is a cone: a shift dx along x changes the clearance by about dx sin(40 deg)
    const double coneSlope = std::sin(design.inputs.coneAngleDeg * M_PI / 180.0);
    const double shift = (clearance - p.getReal("ice-gap")) / coneSlope;
    for (std::size_t i = sheet.firstParticle; i < sheet.firstParticle + sheet.particleCount; ++i)
      st.position[i].x() += shift;
  }
  // drift: every particle starts at the ice speed; the upstream columns are driven
  double sheetMinX = 1e300;
  for (std::size_t i = sheet.firstParticle; i < sheet.firstParticle + sheet.particleCount; ++i)
    sheetMinX = std::min(sheetMinX, st.position[i].x());
  const double drivenEdge = sheetMinX + sheet.diameter * (double(p.getInteger("driven-rows")) - 0.5);
  std::size_t driven = 0;
  for (std::size_t i = sheet.firstParticle; i < sheet.firstParticle + sheet.particleCount; ++i) {
    st.velocity[i] = {speed, 0, 0};
    if (st.position[i].x() < drivenEdge) {
      st.flags[i] |= ice::kParticlePrescribed;
      ++driven;
    }
  }
  const double bondStep = bonds->advisedTimeStep(ps);
  if (log) {
    *log << "spar-ice: " << sheet.particleCount << " ice particles (D = " << sheet.diameter << " m, " << spec.layers
         << " layers), " << sheet.bondCount << " bonds, " << driven << " driven; hull waterline radius "
         << design.waterlineRadius << " m, mass " << design.mass << " kg; mooring " << mooringKind << "\n"
         << "  sheet: y " << sheet.lower.y() << " .. " << sheet.upper.y() << " m, z " << sheet.bottomZ << " .. "
         << sheet.topZ << " m (floating), leading edge " << p.getReal("ice-gap") << " m from the hull\n";
    if (wc.timeStep > bondStep)
      *log << "warning: dt = " << wc.timeStep << " s exceeds the bonded lattice's advised step " << bondStep << " s\n";
  }
  adviseTimeStep(world, speed + 1.0, ctx);

  std::vector<std::string> cols = {"time_s",    "ice_Fx_N",  "ice_Fy_N", "ice_Fz_N", "ice_Mx_Nm", "ice_My_Nm",
                                   "ice_Mz_Nm", "surge_m",   "sway_m",   "heave_m",  "roll_deg",  "pitch_deg",
                                   "yaw_deg",   "broken_bonds", "intact_bonds", "hull_contacts"};
  for (const auto& c : hull.loadColumns()) cols.push_back(c);
  CsvWriter csv(ctx.outDir / "timeseries.csv", cols);
  BrokenBondsWriter broken(ctx.outDir / "broken_bonds.csv");
  std::optional<VtkSeriesWriter> vtk;
  if (ctx.vtkEvery > 0) vtk.emplace(ctx.outDir);
  std::vector<double> intact, row, loadValues;

  const double duration = p.getReal("duration");
  const long totalSteps = std::lround(duration / wc.timeStep);
  const long stepsPerSample = std::max(1L, std::lround(p.getReal("output-interval") / wc.timeStep));
  hydro::Vector6d iceSum = hydro::Vector6d::Zero(), iceMean = hydro::Vector6d::Zero();
  hydro::Vector6d iceMax = hydro::Vector6d::Constant(-1e300);
  hydro::Vector6d iceAll = hydro::Vector6d::Zero();
  long samples = 0;
  auto sample = [&](long stepsInInterval) {
    if (stepsInInterval > 0) iceMean = iceSum / double(stepsInInterval);
    iceSum.setZero();
    const hydro::HullState& hs = hull.state();
    row.assign({world.time(), iceMean(0), iceMean(1), iceMean(2), iceMean(3), iceMean(4), iceMean(5),
                hs.position(0), hs.position(1), hs.position(2), hs.position(3) * 180 / M_PI,
                hs.position(4) * 180 / M_PI, hs.position(5) * 180 / M_PI, double(bonds->brokenCount()),
                double(bonds->intactCount()), double(world.iceContactCount(hull.body()))});
    loadValues.clear();
    hull.loadValues(loadValues);
    row.insert(row.end(), loadValues.begin(), loadValues.end());
    csv.row(row);
    broken.write(*bonds);
    if (vtk && samples % ctx.vtkEvery == 0) {
      bonds->intactBondsPerParticle(st.size(), intact);
      vtk->write(world.time(), st, {{"intact_bonds", &intact}});
    }
    ++samples;
  };
  Progress progress(log, "spar-ice", duration, ctx.quiet);
  sample(0);
  for (long s = 1; s <= totalSteps; ++s) {
    world.step();
    iceSum += hull.iceWrench();
    if (s % stepsPerSample == 0 || s == totalSteps) {
      ps.checkFinite(world.time());
      const long inInterval = s % stepsPerSample == 0 ? stepsPerSample : s % stepsPerSample;
      sample(inInterval);
      iceAll += iceMean * double(inInterval);
      iceMax = iceMax.cwiseMax(iceMean);
      progress.update(world.time(), "broken bonds " + std::to_string(bonds->brokenCount()) + ", ice Fx " +
                                        std::to_string(iceMean(0) / 1e6) + " MN");
    }
  }
  progress.finish(world.time());
  const hydro::Vector6d meanIce = iceAll / double(std::max(1L, totalSteps));
  SummaryWriter sum(ctx.outDir / "summary.ini", "IceBond spar-ice scene results");
  sum.add("ice_particles", double(sheet.particleCount));
  sum.add("bonds", double(sheet.bondCount));
  sum.add("broken_bonds", double(bonds->brokenCount()));
  sum.add("mean_ice_Fx_N", meanIce(0), "over the whole run");
  sum.add("mean_ice_Fz_N", meanIce(2));
  sum.add("max_ice_Fx_N", iceMax(0), "largest output-interval mean");
  sum.add("max_ice_Fz_N", iceMax(2));
  sum.add("final_surge_m", hull.state().position(0));
  sum.add("simulated_s", world.time());
  if (log)
    *log << "spar-ice: " << bonds->brokenCount() << " bonds broke; mean ice Fx " << meanIce(0) / 1e6
         << " MN, max " << iceMax(0) / 1e6 << " MN; outputs in " << ctx.outDir.string() << "\n";
  return 0;
}

const SceneRegistrar kSparIce(SceneDefinition{
    "spar-ice", "level ice drifting against the moored Arctic Spar (bonds, hull, mooring in one loop)", declareSparIce,
    runSparIce});

}  // namespace
}  // namespace icebond::scenes
