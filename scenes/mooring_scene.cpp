// Scenes `mooring-static` and `mooring-surge-decay`: the Arctic Spar mooring design (DESIGN.md
// section 6, docs/mooring.md) with its catenary shapes, offset curve and 6x6 stiffness; and a
// surge-only free decay of a rigid mass M + A11 on the dynamic lines (the full 6-DOF decay with
// the hull is the `free-decay` scene).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <memory>

#include "mooring/arctic_spar_mooring.h"
#include "mooring/moordyn_reader.h"
#include "runtime/output.h"
#include "runtime/scene_common.h"

namespace icebond::scenes {
namespace {

using mooring::ArcticSparMooringDesign;
using mooring::ArcticSparMooringDesignInputs;

void declareDesign(Parameters& p) {
  const ArcticSparMooringDesignInputs d;
  p.positive("hull-mass", d.hullMass, "kg", "hull mass M");
  p.positive("hull-diameter", d.hullDiameter, "m", "lower-cylinder diameter (surge added mass)");
  p.positive("draft", d.draft, "m", "draft (surge added mass rho pi R^2 draft Ca)");
  p.real("surge-added-mass-coefficient", d.surgeAddedMassCoefficient, "-", "strip-theory Ca", 0.0, 10.0);
  p.positive("water-depth", d.waterDepth, "m", "water depth");
  p.integer("lines", d.lineCount, "number of lines (line 8 must exist)", 8, 64);
  p.positive("fairlead-radius", d.fairleadRadius, "m", "fairlead radius on the hull");
  p.real("fairlead-z", d.fairleadZ, "m", "fairlead height (negative: below still water)", -1e4, 0.0);
  p.positive("grounded-length", d.groundedLengthAtRest, "m", "chain on the seabed at rest, every line");
  p.integer("segments", d.segmentCount, "lumped-mass segments per line", 2, 10000);
  p.positive("surge-period", d.surgePeriod, "s", "target surge natural period");
  p.positive("line8-tension", d.line8TensionTarget, "N", "target line-8 top tension at the mean offset");
  p.real("ice-load", d.meanIceLoad, "N", "mean ice load along +x the design offset is computed for", 0.0, 1e9);
}

ArcticSparMooringDesignInputs readDesign(const Parameters& p) {
  ArcticSparMooringDesignInputs d;
  d.hullMass = p.getReal("hull-mass");
  d.hullDiameter = p.getReal("hull-diameter");
  d.draft = p.getReal("draft");
  d.surgeAddedMassCoefficient = p.getReal("surge-added-mass-coefficient");
  d.waterDepth = p.getReal("water-depth");
  d.lineCount = static_cast<int>(p.getInteger("lines"));
  d.fairleadRadius = p.getReal("fairlead-radius");
  d.fairleadZ = p.getReal("fairlead-z");
  d.groundedLengthAtRest = p.getReal("grounded-length");
  d.segmentCount = static_cast<int>(p.getInteger("segments"));
  d.surgePeriod = p.getReal("surge-period");
  d.line8TensionTarget = p.getReal("line8-tension");
  d.meanIceLoad = p.getReal("ice-load");
  return d;
}

void declareStatic(Parameters& p) {
  declareDesign(p);
  p.positive("offset-max", 20.0, "m", "offset curve from -offset-max to +offset-max in surge");
  p.real("settle", 120.0, "s", "relax the lumped-mass lines this long and compare with the catenary (0: skip)", 0.0,
         1e5);
}

int runStatic(const RunContext& ctx) {
  const Parameters& p = ctx.params;
  const ArcticSparMooringDesign d = mooring::designArcticSparMooring(readDesign(p));
  if (ctx.log) *ctx.log << d.report();
  { std::ofstream(ctx.outDir / "design.txt") << d.report(); }
  {
    std::ofstream md(ctx.outDir / "arctic_spar_moordyn.dat");
    mooring::writeMoorDyn(d.config, md, "IceBond reference Arctic Spar mooring (designed by mooring-static)");
  }
  mooring::MooringSystemConfig qs = d.config;
  qs.model = mooring::MooringModel::QuasiStaticCatenary;
  const mooring::MooringSystem system(qs);
  // catenary shapes at rest and at the mean offset
  {
    CsvWriter csv(ctx.outDir / "catenary_shape.csv",
                  {"state_mean_offset", "line", "arc_length_m", "x_m", "y_m", "z_m", "tension_N"});
    for (int state = 0; state < 2; ++state) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      if (state == 1) pose.translation().x() = d.meanOffset;
      const auto sols = system.staticSolutions(pose);
      for (int i = 0; i < system.lineCount(); ++i) {
        const Eigen::Vector3d a = d.config.lines[i].anchor, f = system.fairleadWorld(i, pose);
        const Eigen::Vector3d r = f - a;
        const double span = std::hypot(r.x(), r.y());
        std::vector<double> arc(101), xs, zs, ts;
        for (int k = 0; k <= 100; ++k) arc[k] = d.unstretchedLength * k / 100.0;
        mooring::catenaryShape(system.catenaryLine(i), sols[i], arc, xs, zs, &ts);
        for (int k = 0; k <= 100; ++k)
          csv.row({double(state), double(i + 1), arc[k], a.x() + xs[k] * r.x() / span, a.y() + xs[k] * r.y() / span,
                   a.z() + zs[k], ts[k]});
      }
    }
  }
  // 6x6 stiffness at rest and at the mean offset
  {
    const char* dof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    std::ofstream out(ctx.outDir / "stiffness_6x6.csv");
    out << "state,row,surge,sway,heave,roll,pitch,yaw\n" << std::setprecision(10);
    for (int state = 0; state < 2; ++state) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      if (state == 1) pose.translation().x() = d.meanOffset;
      const auto k = system.stiffness(pose);
      for (int i = 0; i < 6; ++i) {
        out << (state ? "mean_offset" : "rest") << "," << dof[i];
        for (int j = 0; j < 6; ++j) out << "," << k(i, j);
        out << "\n";
      }
    }
  }
  // offset curve
  {
    CsvWriter csv(ctx.outDir / "offset_curve.csv", {"surge_m", "mooring_Fx_N", "mooring_Fz_N", "mooring_My_Nm",
                                                   "tension_line01_N", "tension_line08_N", "grounded_line08_m"});
    const double xm = p.getReal("offset-max");
    for (int k = -100; k <= 100; ++k) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation().x() = xm * k / 100.0;
      const auto w = system.staticWrench(pose);
      const auto s = system.staticSolutions(pose);
      csv.row({pose.translation().x(), w(0), w(2), w(4), s[0].topTension(), s[7].topTension(), s[7].groundedLength});
    }
  }
  SummaryWriter sum(ctx.outDir / "summary.ini", "IceBond mooring-static: Arctic Spar mooring design");
  sum.add("chain_nominal_diameter_m", d.chainNominalDiameter);
  sum.add("chain_mass_per_length_kg_per_m", d.chain.massPerLength);
  sum.add("chain_axial_stiffness_N", d.chain.axialStiffness);
  sum.add("line_length_m", d.unstretchedLength);
  sum.add("anchor_radius_m", d.anchorRadius);
  sum.add("pretension_N", d.pretension, "top tension per line at rest (catenary)");
  sum.add("horizontal_pretension_N", d.horizontalPretension);
  sum.add("vertical_load_on_hull_N", d.verticalLoadOnHull, "sum over lines, downwards, at rest");
  sum.add("surge_stiffness_N_per_m", d.surgeStiffness);
  sum.add("surge_stiffness_target_N_per_m", d.surgeStiffnessTarget);
  sum.add("surge_period_estimate_s", d.surgePeriodEstimate, "2 pi sqrt((M + A11)/K11)");
  sum.add("mean_offset_m", d.meanOffset, "under the mean ice load");
  sum.add("tension_line08_at_mean_offset_N", d.line8TensionAtMeanOffset);
  sum.add("tension_line01_at_mean_offset_N", d.line1TensionAtMeanOffset);
  const double settle = p.getReal("settle");
  if (settle > 0) {
    // built unsettled, then relaxed here with progress lines (the same steps as in makeArcticSparMooring)
    auto dyn = mooring::makeArcticSparMooring(d, mooring::MooringModel::LumpedMass, Eigen::Isometry3d::Identity(), 0.0);
    Progress progress(ctx.log, "settle", settle, ctx.quiet);
    dyn->settle(Eigen::Isometry3d::Identity(), settle, 0.5, [&](double fraction) { progress.update(fraction * settle); });
    hydro::HullState rest;
    const auto w = dyn->wrench(rest);
    sum.add("lumped_mass_pretension_N", dyn->values()[7], "settled lumped-mass line 8");
    sum.add("lumped_mass_vertical_load_N", -w(2));
    sum.add("lumped_mass_line_time_step_s", dyn->lineTimeStep());
    if (ctx.log)
      *ctx.log << "lumped-mass lines settled " << settle << " s: pretension " << dyn->values()[7] << " N (catenary "
               << d.pretension << " N), vertical load " << -w(2) << " N, line step " << dyn->lineTimeStep() << " s\n";
  }
  if (ctx.log) *ctx.log << "wrote design.txt, arctic_spar_moordyn.dat, catenary_shape.csv, stiffness_6x6.csv, offset_curve.csv, summary.ini\n";
  return 0;
}

void declareDecay(Parameters& p) {
  declareDesign(p);
  p.text("model", "lumped-mass", "mooring model", {"lumped-mass", "quasi-static"});
  p.real("initial-offset", 5.0, "m", "initial surge offset (released at rest)", -100.0, 100.0);
  p.positive("duration", 1200.0, "s", "simulated time");
  p.positive("dt", 0.05, "s", "hull time step (lines sub-step at their stable step)");
  p.positive("output-interval", 1.0, "s", "time-series sample interval");
}

int runDecay(const RunContext& ctx) {
  const Parameters& p = ctx.params;
  const ArcticSparMooringDesign d = mooring::designArcticSparMooring(readDesign(p));
  const bool lumped = p.getText("model") == "lumped-mass";
  const double x0 = p.getReal("initial-offset"), duration = p.getReal("duration"), dt = p.getReal("dt");
  checkStepCount(duration, dt);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().x() = x0;
  auto system = mooring::makeArcticSparMooring(
      d, lumped ? mooring::MooringModel::LumpedMass : mooring::MooringModel::QuasiStaticCatenary, pose, 120.0);
  const double mass = d.inputs.hullMass + d.inputs.surgeAddedMass();
  // the mooring's surge force at rest balances nothing else here: subtract it so x = 0 is equilibrium
  hydro::HullState zero;
  zero.pose = Eigen::Isometry3d::Identity();
  const double restForce = system->staticWrench(zero.pose)(0);
  std::vector<std::string> cols = {"time_s", "surge_m", "surge_velocity_m_per_s", "mooring_Fx_N"};
  for (const auto& c : system->columns()) cols.push_back(c);
  CsvWriter csv(ctx.outDir / "timeseries.csv", cols);
  double x = x0, v = 0, t = 0, nextSample = 0;
  std::vector<double> upCrossings;
  double previousX = x;
  Progress progress(ctx.log, "mooring-surge-decay", duration, ctx.quiet);
  auto stateOf = [](double time, double pos, double vel) {
    hydro::HullState s;
    s.time = time;
    s.position(0) = pos;
    s.velocity(0) = vel;
    s.pose = Eigen::Isometry3d::Identity();
    s.pose.translation().x() = pos;
    return s;
  };
  while (t < duration - 1e-9) {
    const auto s0 = stateOf(t, x, v);
    const double fx = system->wrench(s0)(0) - restForce;
    if (t >= nextSample - 1e-9) {
      std::vector<double> row = {t, x, v, fx};
      for (double value : system->values()) row.push_back(value);
      csv.row(row);
      nextSample += p.getReal("output-interval");
      progress.update(t);
    }
    v += dt * fx / mass;  // symplectic Euler on the rigid surge mass
    x += dt * v;
    t += dt;
    system->advance(s0, stateOf(t, x, v), dt);
    if (previousX < 0 && x >= 0) upCrossings.push_back(t - dt * x / (x - previousX));
    previousX = x;
  }
  progress.finish(t);
  if (lumped) {
    CsvWriter nodes(ctx.outDir / "line_nodes_final.csv", {"line", "node", "x_m", "y_m", "z_m"});
    for (int i = 0; i < system->lineCount(); ++i)
      for (int n = 0; n < system->line(i).nodeCount(); ++n) {
        const Eigen::Vector3d& r = system->line(i).nodePosition(n);
        nodes.row({double(i + 1), double(n), r.x(), r.y(), r.z()});
      }
  }
  double period = 0;
  if (upCrossings.size() >= 2) period = (upCrossings.back() - upCrossings.front()) / (upCrossings.size() - 1);
  SummaryWriter sum(ctx.outDir / "summary.ini", "IceBond mooring-surge-decay: rigid surge mass on the Arctic Spar mooring");
  sum.add("model", p.getText("model"));
  sum.add("surge_mass_kg", mass, "M + A11");
  sum.add("surge_period_measured_s", period, "mean of zero up-crossing intervals");
  sum.add("surge_period_design_s", d.surgePeriodEstimate, "2 pi sqrt((M + A11)/K11), catenary K11");
  sum.add("surge_period_paper_s", 272.3, "Jang & Kim 2021 Table 2");
  sum.add("final_amplitude_m", std::abs(x));
  if (ctx.log) {
    char line[256];
    std::snprintf(line, sizeof(line), "surge decay (%s): period %.2f s over %zu up-crossings (design %.2f s, paper 272.3 s)\n",
                  p.getText("model").c_str(), period, upCrossings.size(), d.surgePeriodEstimate);
    *ctx.log << line;
  }
  return 0;
}

const SceneRegistrar kMooringStatic(SceneDefinition{
    "mooring-static", "Arctic Spar mooring design: catenary shapes, offset curve, 6x6 stiffness, MoorDyn file",
    declareStatic, runStatic});
const SceneRegistrar kMooringDecay(SceneDefinition{
    "mooring-surge-decay", "surge-only free decay of M + A11 on the Arctic Spar mooring (dynamic or quasi-static lines)",
    declareDecay, runDecay});

}  // namespace
}  // namespace icebond::scenes
