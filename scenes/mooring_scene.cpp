// Scenes `mooring-static` and `mooring-surge-decay`: the Arctic Spar mooring design (DESIGN.md
// section 6, docs/mooring.md) with its catenary shapes, offset curve and 6x6 stiffness; and a
// surge-only free decay of a rigid mass M + A11 on the dynamic lines (the full 6-DOF decay with
// the hull is the `free-decay` scene).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <vector>

#include "hydro/dof_names.h"
#include "mooring/arctic_spar_mooring.h"
#include "mooring/moordyn_reader.h"
#include "runtime/output.h"
#include "runtime/scene_common.h"
#include "runtime/stepped_scene.h"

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
    const auto& dof = hydro::kDofNames;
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

// A rigid surge mass M + A11 on the lines, integrated here by symplectic Euler; the lines sub-step
// inside advance(). A stepped scene (runtime/stepped_scene.h): checkpoints, resume, SIGINT/SIGTERM.
class SurgeDecayScene final : public SteppedScene {
 public:
  void build(const RunContext& ctx) override {
    const Parameters& p = ctx.params;
    m_outDir = ctx.outDir;
    m_log = ctx.log;
    m_modelName = p.getText("model");
    m_design = mooring::designArcticSparMooring(readDesign(p));
    m_lumped = m_modelName == "lumped-mass";
    m_x = p.getReal("initial-offset");
    m_duration = p.getReal("duration");
    m_dt = p.getReal("dt");
    m_interval = p.getReal("output-interval");
    checkStepCount(m_duration, m_dt);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().x() = m_x;
    m_system = mooring::makeArcticSparMooring(
        m_design, m_lumped ? mooring::MooringModel::LumpedMass : mooring::MooringModel::QuasiStaticCatenary, pose, 120.0);
    m_mass = m_design.inputs.hullMass + m_design.inputs.surgeAddedMass();
    // the mooring's surge force at rest balances nothing else here: subtract it so x = 0 is equilibrium
    m_restForce = m_system->staticWrench(Eigen::Isometry3d::Identity())(0);
    m_previousX = m_x;
  }
  void openOutputs(const RunContext&, bool append) override {
    std::vector<std::string> cols = {"time_s", "surge_m", "surge_velocity_m_per_s", "mooring_Fx_N"};
    for (const auto& c : m_system->columns()) cols.push_back(c);
    m_csv.emplace(m_outDir / "timeseries.csv", cols, append);
  }
  double timeStep() const override { return m_dt; }
  double duration() const override { return m_duration; }
  double outputInterval() const override { return m_dt; }
  double time() const override { return m_t; }
  void step() override {
    const hydro::HullState s0 = stateOf(m_t, m_x, m_v);
    const double fx = m_system->wrench(s0)(0) - m_restForce;
    m_v += m_dt * fx / m_mass;  // symplectic Euler on the rigid surge mass
    m_x += m_dt * m_v;
    m_t += m_dt;
    m_system->advance(s0, stateOf(m_t, m_x, m_v), m_dt);
    if (m_previousX < 0 && m_x >= 0) m_upCrossings.push_back(m_t - m_dt * m_x / (m_x - m_previousX));
    m_previousX = m_x;
  }
  // The loop calls it every step (outputInterval() is dt); a row every output-interval. The row of time t
  // holds the force of the step that starts there, the force this integrator applies (the lines' forces
  // at the state advance() ended on, which the next step reuses).
  void record(long) override {
    if (m_t < m_nextSample - 1e-9) return;
    m_row = {m_t, m_x, m_v, m_system->wrench(stateOf(m_t, m_x, m_v))(0) - m_restForce};
    for (double value : m_system->values()) m_row.push_back(value);
    m_csv->row(m_row);
    m_nextSample += m_interval;
  }
  void checkHealth() const override {
    if (!std::isfinite(m_x) || !std::isfinite(m_v))
      throw std::runtime_error("mooring-surge-decay: the surge went non-finite at t = " + std::to_string(m_t) +
                               " s (lower 'dt')");
  }
  std::vector<std::filesystem::path> growingOutputs() const override { return {m_outDir / "timeseries.csv"}; }
  void flushOutputs() override {
    if (m_csv) m_csv->flush();
  }
  void writeSummary(const RunContext&, bool complete) override;
  // exit 4: fewer than 2 up-crossings, so no period was measured (the summary says so)
  int completedExitCode() const override { return m_upCrossings.size() >= 2 ? 0 : 4; }
  void saveState(StateWriter& out) const override {
    out.tag("mooring-surge-decay");
    out.write(m_dt);
    m_system->saveState(out);
    out.write(m_t);
    out.write(m_x);
    out.write(m_v);
    out.write(m_nextSample);
    out.write(m_previousX);
    out.writeVector(m_upCrossings);
  }
  void loadState(StateReader& in) override {
    in.expectTag("mooring-surge-decay");
    if (in.read<double>() != m_dt) throw CheckpointError("checkpoint's time step differs from the rebuilt scene's");
    m_system->loadState(in);
    in.read(m_t);
    in.read(m_x);
    in.read(m_v);
    in.read(m_nextSample);
    in.read(m_previousX);
    in.readVector(m_upCrossings);
  }

 private:
  static hydro::HullState stateOf(double time, double pos, double vel) {
    hydro::HullState s;
    s.time = time;
    s.position(0) = pos;
    s.velocity(0) = vel;
    s.pose = Eigen::Isometry3d::Identity();
    s.pose.translation().x() = pos;
    return s;
  }
  std::filesystem::path m_outDir;
  std::ostream* m_log = nullptr;
  std::string m_modelName;
  ArcticSparMooringDesign m_design;
  bool m_lumped = true;
  std::unique_ptr<mooring::MooringSystem> m_system;
  double m_mass = 0.0, m_restForce = 0.0, m_duration = 0.0, m_dt = 0.0, m_interval = 0.0;
  double m_x = 0.0, m_v = 0.0, m_t = 0.0, m_nextSample = 0.0, m_previousX = 0.0;  // state (checkpointed)
  std::vector<double> m_upCrossings, m_row;
  std::optional<CsvWriter> m_csv;
};

void SurgeDecayScene::writeSummary(const RunContext&, bool complete) {
  flushOutputs();
  SummaryWriter sum(m_outDir / "summary.ini", "IceBond mooring-surge-decay: rigid surge mass on the Arctic Spar mooring");
  if (!complete) {
    sum.add("complete", std::string("false"), "stopped before 'duration'; no period is claimed");
    sum.add("simulated_s", m_t);
    return;
  }
  if (m_lumped) {
    CsvWriter nodes(m_outDir / "line_nodes_final.csv", {"line", "node", "x_m", "y_m", "z_m"});
    for (int i = 0; i < m_system->lineCount(); ++i)
      for (int n = 0; n < m_system->line(i).nodeCount(); ++n) {
        const Eigen::Vector3d& r = m_system->line(i).nodePosition(n);
        nodes.row({double(i + 1), double(n), r.x(), r.y(), r.z()});
      }
  }
  const bool measured = m_upCrossings.size() >= 2;
  const double period = measured ? (m_upCrossings.back() - m_upCrossings.front()) / (m_upCrossings.size() - 1) : 0.0;
  sum.add("model", m_modelName);
  sum.add("surge_mass_kg", m_mass, "M + A11");
  if (measured)
    sum.add("surge_period_measured_s", period, "mean of zero up-crossing intervals");
  else
    sum.add("surge_period_measured_s", std::string("not measured"), "fewer than 2 up-crossings: run longer");
  sum.add("surge_period_design_s", m_design.surgePeriodEstimate, "2 pi sqrt((M + A11)/K11), catenary K11");
  sum.add("surge_period_paper_s", 272.3, "Jang & Kim 2021 Table 2");
  sum.add("final_amplitude_m", std::abs(m_x));
  if (m_log) {
    char line[256];
    if (measured)
      std::snprintf(line, sizeof(line), "surge decay (%s): period %.2f s over %zu up-crossings (design %.2f s, paper 272.3 s)\n",
                    m_modelName.c_str(), period, m_upCrossings.size(), m_design.surgePeriodEstimate);
    else
      std::snprintf(line, sizeof(line), "surge decay (%s): %zu up-crossing(s) in %.6g s: no period measured; run longer "
                    "(design period %.2f s)\n", m_modelName.c_str(), m_upCrossings.size(), m_duration,
                    m_design.surgePeriodEstimate);
    *m_log << line;
  }
}

int runDecay(const RunContext& ctx) {
  SurgeDecayScene scene;
  return runSteppedScene(scene, ctx);
}

const SceneRegistrar kMooringStatic(SceneDefinition{
    "mooring-static", "Arctic Spar mooring design: catenary shapes, offset curve, 6x6 stiffness, MoorDyn file",
    declareStatic, runStatic});
const SceneRegistrar kMooringDecay(SceneDefinition{
    "mooring-surge-decay", "surge-only free decay of M + A11 on the Arctic Spar mooring (dynamic or quasi-static lines)",
    declareDecay, runDecay, [] { return std::unique_ptr<SteppedScene>(new SurgeDecayScene()); }});

}  // namespace
}  // namespace icebond::scenes
