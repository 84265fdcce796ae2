// Scene `mooring`: a MoorDyn v2 file driven by a prescribed fairlead motion, as MoorDyn's own driver
// does (docs/mooring.md, "MoorDyn driver"):
//   icebond run mooring --set moordyn=FILE [--set motion=sinusoid --set amplitude-surge=5 --set period-surge=100]
//                       [--set motion=file --set motion-file=MOTION.csv] --out DIR
// The vessel reference point moves by a sinusoid per DOF (amplitude, period) or by a CSV of 6-DOF motion
// over time (time_s, surge_m, sway_m, heave_m, roll_deg, pitch_deg, yaw_deg; linear between rows). Before
// t = 0 the lines settle with the fairleads held at the start pose, as the file's dtIC, TmaxIC and threshIC
// say (MoorDyn-C's defaults otherwise), and the residual is reported. Writes timeseries.csv (motion, each
// line's fairlead tension and force on the vessel), nodes.csv (every node's position at node-interval) and
// summary.ini. Options the file gives that change nothing here are listed in the log; tScheme stops the run.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/decimal.h"
#include "hydro/dof_names.h"
#include "hydro/hull_dynamics.h"
#include "mooring/moordyn_reader.h"
#include "mooring/mooring_system.h"
#include "runtime/output.h"
#include "runtime/scene_common.h"
#include "runtime/stepped_scene.h"

namespace icebond::scenes {
namespace {

constexpr const auto& kDof = hydro::kDofNames;

// Prescribed 6-DOF motion of the vessel reference point [m, rad].
class PrescribedMotion {
 public:
  // x_k(t) = r(t) A_k sin(2 pi t / T_k + phase_k), with the smooth ramp r(t) = (1 - cos(pi t / ramp)) / 2
  // up to t = ramp and 1 after it (ramp = 0: none, full amplitude and velocity from t = 0)
  static PrescribedMotion sinusoid(const hydro::Vector6d& amplitude, const hydro::Vector6d& period,
                                   const hydro::Vector6d& phase = hydro::Vector6d::Zero(), double ramp = 0.0) {
    PrescribedMotion m;
    m.m_amplitude = amplitude;
    m.m_period = period;
    m.m_phase = phase;
    m.m_ramp = ramp;
    return m;
  }
  static PrescribedMotion fromCsv(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw ParameterError("parameter 'motion-file' = '" + file.string() + "' cannot be opened");
    PrescribedMotion m;
    m.m_table = true;
    std::string line;
    bool header = false;
    for (int n = 1; std::getline(in, line); ++n) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      std::stringstream s(line);
      std::string cell;
      std::vector<double> v;
      bool numbers = true;
      while (std::getline(s, cell, ',')) {
        cell = trimmed(cell);
        double x = 0.0;
        if (parseDecimal(cell, x) != DecimalParse::Ok) {
          numbers = false;
          break;
        }
        v.push_back(x);
      }
      if (!numbers && !header && m.m_time.empty() && v.empty()) {  // a header: the first line, not numbers
        header = true;
        continue;
      }
      if (!numbers)
        throw ParameterError("motion file " + file.string() + ":" + std::to_string(n) + ": '" + cell +
                             "' is not a finite number");
      if (v.size() != 7)
        throw ParameterError("motion file " + file.string() + ":" + std::to_string(n) + ": needs 7 columns (time_s, "
                             "surge_m, sway_m, heave_m, roll_deg, pitch_deg, yaw_deg), has " + std::to_string(v.size()));
      if (!m.m_time.empty() && !(v[0] > m.m_time.back()))
        throw ParameterError("motion file " + file.string() + ":" + std::to_string(n) + ": time " +
                             std::to_string(v[0]) + " s does not increase");
      m.m_time.push_back(v[0]);
      hydro::Vector6d x;
      for (int k = 0; k < 6; ++k) x(k) = k < 3 ? v[1 + k] : v[1 + k] * M_PI / 180.0;
      m.m_rows.push_back(x);
    }
    if (m.m_time.size() < 2) throw ParameterError("motion file " + file.string() + " needs at least two rows");
    return m;
  }
  double endTime() const { return m_table ? m_time.back() : INFINITY; }
  double startTime() const { return m_table ? m_time.front() : 0.0; }
  hydro::Vector6d position(double t) const {
    if (!m_table) {
      hydro::Vector6d x = hydro::Vector6d::Zero();
      const double r = m_ramp > 0.0 && t < m_ramp ? 0.5 * (1.0 - std::cos(M_PI * std::max(t, 0.0) / m_ramp)) : 1.0;
      for (int k = 0; k < 6; ++k)
        if (m_amplitude(k) != 0.0) x(k) = r * m_amplitude(k) * std::sin(2 * M_PI * t / m_period(k) + m_phase(k));
      return x;
    }
    if (t <= m_time.front()) return m_rows.front();
    if (t >= m_time.back()) return m_rows.back();
    // the first row at or after t (binary search: a long table costs log n a look-up, not n)
    const std::size_t k = std::size_t(std::lower_bound(m_time.begin() + 1, m_time.end(), t) - m_time.begin());
    const double s = (t - m_time[k - 1]) / (m_time[k] - m_time[k - 1]);
    return (1 - s) * m_rows[k - 1] + s * m_rows[k];
  }
  // Velocity at t by a central difference over dt; within dt/2 of a table's first or last row, the
  // one-sided difference inside the table (the file's own velocity: clamped positions beyond its ends
  // would halve it there).
  hydro::Vector6d velocity(double t, double dt) const {
    if (m_table && t + 0.5 * dt > m_time.back()) return (position(t) - position(t - dt)) / dt;
    if (m_table && t - 0.5 * dt < m_time.front()) return (position(t + dt) - position(t)) / dt;
    return (position(t + 0.5 * dt) - position(t - 0.5 * dt)) / dt;
  }

 private:
  bool m_table = false;
  hydro::Vector6d m_amplitude = hydro::Vector6d::Zero(), m_period = hydro::Vector6d::Ones();
  hydro::Vector6d m_phase = hydro::Vector6d::Zero();
  double m_ramp = 0.0;  // [s]
  std::vector<double> m_time;
  std::vector<hydro::Vector6d> m_rows;
};

hydro::HullState stateAt(const PrescribedMotion& m, double t, double dt) {
  hydro::HullState s;
  s.time = t;
  s.position = m.position(t);
  // a difference of the prescribed motion (exact for a table's linear pieces away from the rows)
  s.velocity = m.velocity(t, dt);
  s.pose = Eigen::Isometry3d::Identity();
  s.pose.linear() = hydro::rotationFromEuler(s.position.tail<3>());
  s.pose.translation() = s.position.head<3>();
  return s;
}

void declareMooringDriver(Parameters& p) {
  p.text("moordyn", "", "MoorDyn v2 input file (required): lines from Fixed anchors to Vessel fairleads");
  p.text("model", "lumped-mass", "line model: lumped-mass (dynamic, as MoorDyn) or catenary (quasi-static)",
         {"lumped-mass", "catenary"});
  p.text("motion", "none", "fairlead motion: none (at rest), sinusoid (amplitude-DOF, period-DOF) or file (motion-file)",
         {"none", "sinusoid", "file"});
  for (int k = 0; k < 6; ++k) {
    const std::string dof = kDof[k];
    p.real("amplitude-" + dof, 0.0, k < 3 ? "m" : "deg", "sinusoid amplitude in " + dof, -1e3, 1e3);
    p.positive("period-" + dof, 100.0, "s", "sinusoid period in " + dof);
    p.real("phase-" + dof, 0.0, "deg", "sinusoid phase in " + dof + ": A sin(2 pi t / T + phase)", -360.0, 360.0);
  }
  p.real("ramp-time", 0.0, "s",
         "sinusoids grow smoothly, (1 - cos(pi t / ramp-time)) / 2 times their amplitude, up to this time (0: full "
         "amplitude and velocity from t = 0, as MoorDyn's driver)", 0.0, 1e6);
  p.text("motion-file", "", "CSV: time_s, surge_m, sway_m, heave_m, roll_deg, pitch_deg, yaw_deg (motion=file)");
  p.positive("duration", 60.0, "s", "simulated time (motion=file: at most the file's last time)");
  p.positive("dt", 0.01, "s", "step of the prescribed motion (the lines sub-step below their stable step and dtM)");
  p.positive("output-interval", 0.1, "s", "time-series sample interval");
  p.real("node-interval", 1.0, "s", "node positions to nodes.csv every this many seconds (0: none)", 0.0, 1e6);
  p.text("initial-condition", "yes", "settle the lines at the start pose first (the file's dtIC, TmaxIC, threshIC)",
         {"yes", "no"});
}

// The driver as a stepped scene (runtime/stepped_scene.h): checkpoints, resume, SIGINT/SIGTERM.
class MooringDriverScene final : public SteppedScene {
 public:
  void build(const RunContext& ctx) override;
  void openOutputs(const RunContext& ctx, bool append) override;
  double timeStep() const override { return m_dt; }
  double duration() const override { return m_duration; }
  double outputInterval() const override { return m_interval; }
  double time() const override { return m_state.time - m_t0; }  // since the motion's start
  void step() override {
    ++m_step;
    const hydro::HullState next = stateAt(m_motion, m_t0 + m_step * m_dt, m_dt);
    m_sys->advance(m_state, next, m_dt);
    m_state = next;
    // every step: a line that blows up takes the others with it within a few sub-steps
    for (int i = 0; i < m_sys->lineCount(); ++i)
      if (!std::isfinite(m_sys->topTension(i)))
        throw std::runtime_error("mooring: line " + std::to_string(i + 1) + " went non-finite at t = " +
                                 std::to_string(m_state.time) + " s (time step too large for the line? lower dtM in the file)");
    if (m_perNodes && m_step % m_perNodes == 0) writeNodes(m_state.time);  // on its own interval
  }
  void record(long stepsInInterval) override;
  void checkHealth() const override {}  // step() checks every line after every step
  std::vector<std::filesystem::path> growingOutputs() const override {
    std::vector<std::filesystem::path> files = {m_outDir / "timeseries.csv"};
    if (m_writesNodes) files.push_back(m_outDir / "nodes.csv");
    return files;
  }
  void flushOutputs() override {
    if (m_csv) m_csv->flush();
    if (m_nodes) m_nodes->flush();
  }
  void writeSummary(const RunContext& ctx, bool complete) override;
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

 private:
  void writeNodes(double t);
  std::filesystem::path m_outDir;
  std::ostream* m_log = nullptr;
  std::string m_file, m_modelName, m_motionKind;
  mooring::MoorDynInput m_in;
  PrescribedMotion m_motion = PrescribedMotion::sinusoid(hydro::Vector6d::Zero(), hydro::Vector6d::Ones());
  mooring::MooringSystemConfig m_config;
  std::unique_ptr<mooring::MooringSystem> m_sys;
  double m_dt = 0.0, m_t0 = 0.0, m_duration = 0.0, m_interval = 0.0;
  long m_steps = 0, m_perNodes = 0;
  bool m_writesNodes = false;
  bool m_icRun = false, m_icConverged = false;  // the initial condition's settling, for summary.ini
  double m_icTime = 0.0, m_icResidual = 0.0;
  // state (checkpointed)
  hydro::HullState m_state;
  std::int64_t m_step = 0;
  std::vector<double> m_maxTension;
  // outputs
  std::optional<CsvWriter> m_csv, m_nodes;
  std::vector<double> m_row;
};

void MooringDriverScene::build(const RunContext& ctx) {
  const Parameters& p = ctx.params;
  m_outDir = ctx.outDir;
  m_log = ctx.log;
  std::ostream& log = *ctx.log;
  m_file = p.getText("moordyn");
  if (m_file.empty()) throw ParameterError("parameter 'moordyn' is required: a MoorDyn v2 input file");
  m_in = mooring::readMoorDynFile(m_file);
  for (const auto& o : m_in.ignoredOptions) log << "mooring: option " << o << " is accepted without effect\n";
  m_motionKind = p.getText("motion");
  if (m_motionKind == "sinusoid") {
    hydro::Vector6d a, t, phase;
    for (int k = 0; k < 6; ++k) {
      a(k) = p.getReal(std::string("amplitude-") + kDof[k]) * (k < 3 ? 1.0 : M_PI / 180.0);
      t(k) = p.getReal(std::string("period-") + kDof[k]);
      phase(k) = p.getReal(std::string("phase-") + kDof[k]) * M_PI / 180.0;
    }
    m_motion = PrescribedMotion::sinusoid(a, t, phase, p.getReal("ramp-time"));
  } else {
    for (int k = 0; k < 6; ++k)
      for (const char* key : {"amplitude-", "phase-"})
        if (p.given(std::string(key) + kDof[k]))
          throw ParameterError(std::string("parameter '") + key + kDof[k] + "' needs motion=sinusoid");
    if (p.given("ramp-time")) throw ParameterError("parameter 'ramp-time' needs motion=sinusoid");
    if (m_motionKind == "file") {
      if (p.getText("motion-file").empty()) throw ParameterError("parameter 'motion' = file needs 'motion-file'");
      m_motion = PrescribedMotion::fromCsv(p.getText("motion-file"));
    }
  }
  m_dt = p.getReal("dt");
  m_t0 = m_motion.startTime();
  m_duration = std::min(p.getReal("duration"), m_motion.endTime() - m_t0);
  m_interval = p.getReal("output-interval");
  const double nodeInterval = p.getReal("node-interval");
  requireRange("output-interval", m_interval, m_dt, true, 1e6, true);

  m_config = m_in.config;
  m_modelName = p.getText("model");
  m_config.model = m_modelName == "catenary" ? mooring::MooringModel::QuasiStaticCatenary : mooring::MooringModel::LumpedMass;
  const hydro::HullState start = stateAt(m_motion, m_t0, m_dt);
  m_sys = std::make_unique<mooring::MooringSystem>(m_config, start.pose);
  const int n = m_sys->lineCount();

  // initial condition: relax at the start pose until every fairlead tension is stationary
  const auto& ic = m_in.initialConditions;
  if (m_config.model == mooring::MooringModel::LumpedMass && p.getText("initial-condition") == "yes") {
    std::vector<double> before(n, 0.0);
    double residual = INFINITY, t = 0.0;
    m_sys->wrench(start);
    for (int i = 0; i < n; ++i) before[i] = m_sys->topTension(i);
    while (t < ic.maximumTime) {
      const double step = std::min(ic.interval, ic.maximumTime - t);
      m_sys->settle(start.pose, step, 0.5);
      t += step;
      m_sys->wrench(start);
      residual = 0.0;
      for (int i = 0; i < n; ++i)
        residual = std::max(residual, std::abs(m_sys->topTension(i) - before[i]) / std::max(m_sys->topTension(i), 1e-300));
      for (int i = 0; i < n; ++i) before[i] = m_sys->topTension(i);
      if (residual < ic.threshold) break;
    }
    const bool converged = residual < ic.threshold;
    log << "mooring: initial condition " << (converged ? "converged" : "NOT converged") << " after " << t
        << " s of relaxation (dtIC " << ic.interval << " s, TmaxIC " << ic.maximumTime << " s"
        << (ic.given ? "" : ", MoorDyn-C defaults") << "): largest relative tension change over dtIC " << residual
        << " (threshIC " << ic.threshold << ")\n";
    m_icRun = true;
    m_icConverged = converged;
    m_icTime = t;
    m_icResidual = residual;
    if (!converged) log << "warning: the lines were not at rest at t = 0: raise TmaxIC in the file\n";
  }
  checkStepCount(m_duration, m_dt);
  m_steps = std::lround(m_duration / m_dt);
  m_perNodes = nodeInterval > 0 ? std::max(1L, std::lround(nodeInterval / m_dt)) : 0;
  m_writesNodes = nodeInterval > 0 && m_config.model == mooring::MooringModel::LumpedMass;
  m_state = start;
  m_maxTension.assign(n, 0.0);
}

void MooringDriverScene::openOutputs(const RunContext&, bool append) {
  const int n = m_sys->lineCount();
  std::vector<std::string> cols = {"time_s", "surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (int i = 0; i < n; ++i) {
    char b[64];
    const int id = i < int(m_in.lineIds.size()) ? m_in.lineIds[i] : i + 1;
    std::snprintf(b, sizeof(b), "line%02d_", id);
    for (const char* q : {"tension_N", "Fx_N", "Fy_N", "Fz_N"}) cols.push_back(std::string(b) + q);
  }
  m_csv.emplace(m_outDir / "timeseries.csv", cols, append);
  if (m_writesNodes)
    m_nodes.emplace(m_outDir / "nodes.csv", std::vector<std::string>{"time_s", "line", "node", "x_m", "y_m", "z_m"},
                    append);
}

void MooringDriverScene::writeNodes(double t) {
  if (!m_nodes) return;
  for (int i = 0; i < m_sys->lineCount(); ++i)
    for (int k = 0; k < m_sys->line(i).nodeCount(); ++k) {
      const Eigen::Vector3d& x = m_sys->line(i).nodePosition(k);
      m_nodes->row({t, double(i + 1), double(k), x.x(), x.y(), x.z()});
    }
}

void MooringDriverScene::record(long stepsInInterval) {
  const hydro::HullState& s = m_state;
  const int n = m_sys->lineCount();
  m_sys->wrench(s);  // fairlead forces at this state (reuses the last line forces when advance ended here)
  m_row.assign({s.time});
  for (int k = 0; k < 6; ++k) m_row.push_back(k < 3 ? s.position(k) : s.position(k) * 180.0 / M_PI);
  const auto sols = m_config.model == mooring::MooringModel::QuasiStaticCatenary ? m_sys->staticSolutions(s.pose)
                                                                                 : std::vector<mooring::CatenarySolution>{};
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    if (m_sys->failed(i)) {
    } else if (m_config.model == mooring::MooringModel::LumpedMass) {
      f = m_sys->line(i).endForce(mooring::LineEnd::B);
    } else {
      // the catenary's fairlead force on the vessel: H towards the anchor, V downwards
      const Eigen::Vector3d fl = m_sys->fairleadWorld(i, s.pose), a = m_config.lines[i].anchor;
      Eigen::Vector3d h(a.x() - fl.x(), a.y() - fl.y(), 0.0);
      h /= std::max(h.norm(), 1e-300);
      f = sols[i].horizontalForce * h - Eigen::Vector3d(0, 0, sols[i].verticalForce);
    }
    m_row.push_back(f.norm());
    m_row.push_back(f.x());
    m_row.push_back(f.y());
    m_row.push_back(f.z());
    m_maxTension[i] = std::max(m_maxTension[i], f.norm());
  }
  m_csv->row(m_row);
  if (stepsInInterval == 0) writeNodes(s.time);  // t = 0
}

void MooringDriverScene::writeSummary(const RunContext& ctx, bool complete) {
  flushOutputs();
  SummaryWriter sum(ctx.outDir / "summary.ini", "IceBond mooring driver results (MoorDyn file " + m_file + ")");
  if (m_icRun) {
    sum.add("initial_condition_time_s", m_icTime);
    sum.add("initial_condition_residual", m_icResidual, "largest relative fairlead-tension change over the last dtIC");
    sum.add("initial_condition_converged", std::string(m_icConverged ? "true" : "false"));
  }
  if (!complete) sum.add("complete", std::string("false"), "stopped before 'duration'");
  sum.add("moordyn_file", m_file);
  sum.add("model", m_modelName);
  sum.add("motion", m_motionKind);
  sum.add("duration_s", m_state.time - m_t0);
  sum.add("line_time_step_s", m_sys->lineTimeStep(), "lumped-mass sub-step");
  for (int i = 0; i < m_sys->lineCount(); ++i) {
    char b[64];
    std::snprintf(b, sizeof(b), "line%02d_max_tension_N", i < int(m_in.lineIds.size()) ? m_in.lineIds[i] : i + 1);
    sum.add(b, m_maxTension[i]);
  }
  if (m_log && complete)
    *m_log << "mooring: " << m_sys->lineCount() << " lines, " << m_steps << " steps of " << m_dt
           << " s; wrote timeseries.csv" << (m_nodes ? ", nodes.csv" : "") << ", summary.ini\n";
}

void MooringDriverScene::saveState(StateWriter& out) const {
  out.tag("mooring");
  out.write(m_dt);
  m_sys->saveState(out);
  out.write(m_step);
  out.write(m_state.time);
  out.write(m_state.position);
  out.write(m_state.velocity);
  out.writeVector(m_maxTension);
}

void MooringDriverScene::loadState(StateReader& in) {
  in.expectTag("mooring");
  if (in.read<double>() != m_dt) throw CheckpointError("checkpoint's time step differs from the rebuilt scene's");
  m_sys->loadState(in);
  in.read(m_step);
  // the state is the prescribed motion's at the checkpoint's step: rebuilt from it, checked against it
  m_state = stateAt(m_motion, m_t0 + m_step * m_dt, m_dt);
  double time = 0.0;
  hydro::Vector6d position, velocity;
  in.read(time);
  in.read(position);
  in.read(velocity);
  if (time != m_state.time || position != m_state.position || velocity != m_state.velocity)
    throw CheckpointError("checkpoint's fairlead motion differs from the rebuilt scene's (motion file changed?)");
  in.readVector(m_maxTension);
}

int runMooringDriver(const RunContext& ctx) {
  MooringDriverScene scene;
  return runSteppedScene(scene, ctx);
}

const SceneRegistrar kMooringDriver(SceneDefinition{
    "mooring", "a MoorDyn v2 file with prescribed fairlead motion (sinusoids or a CSV): tensions, forces, nodes",
    declareMooringDriver, runMooringDriver, [] { return std::unique_ptr<SteppedScene>(new MooringDriverScene()); }});

}  // namespace
}  // namespace icebond::scenes
