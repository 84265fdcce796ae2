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
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/decimal.h"
#include "hydro/hull_dynamics.h"
#include "mooring/moordyn_reader.h"
#include "mooring/mooring_system.h"
#include "runtime/output.h"
#include "runtime/scene_common.h"

namespace icebond::scenes {
namespace {

const char* kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// Prescribed 6-DOF motion of the vessel reference point [m, rad].
class PrescribedMotion {
 public:
  static PrescribedMotion sinusoid(const hydro::Vector6d& amplitude, const hydro::Vector6d& period) {
    PrescribedMotion m;
    m.m_amplitude = amplitude;
    m.m_period = period;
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
      for (int k = 0; k < 6; ++k)
        if (m_amplitude(k) != 0.0) x(k) = m_amplitude(k) * std::sin(2 * M_PI * t / m_period(k));
      return x;
    }
    if (t <= m_time.front()) return m_rows.front();
    if (t >= m_time.back()) return m_rows.back();
    std::size_t k = 1;
    while (m_time[k] < t) ++k;
    const double s = (t - m_time[k - 1]) / (m_time[k] - m_time[k - 1]);
    return (1 - s) * m_rows[k - 1] + s * m_rows[k];
  }

 private:
  bool m_table = false;
  hydro::Vector6d m_amplitude = hydro::Vector6d::Zero(), m_period = hydro::Vector6d::Ones();
  std::vector<double> m_time;
  std::vector<hydro::Vector6d> m_rows;
};

hydro::HullState stateAt(const PrescribedMotion& m, double t, double dt) {
  hydro::HullState s;
  s.time = t;
  s.position = m.position(t);
  // central difference of the prescribed motion (exact for a table's linear pieces away from the rows)
  s.velocity = (m.position(t + 0.5 * dt) - m.position(t - 0.5 * dt)) / dt;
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
  }
  p.text("motion-file", "", "CSV: time_s, surge_m, sway_m, heave_m, roll_deg, pitch_deg, yaw_deg (motion=file)");
  p.positive("duration", 60.0, "s", "simulated time (motion=file: at most the file's last time)");
  p.positive("dt", 0.01, "s", "step of the prescribed motion (the lines sub-step below their stable step and dtM)");
  p.positive("output-interval", 0.1, "s", "time-series sample interval");
  p.real("node-interval", 1.0, "s", "node positions to nodes.csv every this many seconds (0: none)", 0.0, 1e6);
  p.text("initial-condition", "yes", "settle the lines at the start pose first (the file's dtIC, TmaxIC, threshIC)",
         {"yes", "no"});
}

int runMooringDriver(const RunContext& ctx) {
  const Parameters& p = ctx.params;
  std::ostream& log = *ctx.log;
  const std::string file = p.getText("moordyn");
  if (file.empty()) throw ParameterError("parameter 'moordyn' is required: a MoorDyn v2 input file");
  const mooring::MoorDynInput in = mooring::readMoorDynFile(file);
  for (const auto& o : in.ignoredOptions) log << "mooring: option " << o << " is accepted without effect\n";
  const std::string motionKind = p.getText("motion");
  PrescribedMotion motion = PrescribedMotion::sinusoid(hydro::Vector6d::Zero(), hydro::Vector6d::Ones());
  if (motionKind == "sinusoid") {
    hydro::Vector6d a, t;
    for (int k = 0; k < 6; ++k) {
      a(k) = p.getReal(std::string("amplitude-") + kDof[k]) * (k < 3 ? 1.0 : M_PI / 180.0);
      t(k) = p.getReal(std::string("period-") + kDof[k]);
    }
    motion = PrescribedMotion::sinusoid(a, t);
  } else if (motionKind == "file") {
    if (p.getText("motion-file").empty()) throw ParameterError("parameter 'motion' = file needs 'motion-file'");
    motion = PrescribedMotion::fromCsv(p.getText("motion-file"));
  } else {
    for (int k = 0; k < 6; ++k)
      if (p.given(std::string("amplitude-") + kDof[k]))
        throw ParameterError(std::string("parameter 'amplitude-") + kDof[k] + "' needs motion=sinusoid");
  }
  const double dt = p.getReal("dt"), t0 = motion.startTime();
  const double duration = std::min(p.getReal("duration"), motion.endTime() - t0);
  const double interval = p.getReal("output-interval"), nodeInterval = p.getReal("node-interval");
  requireRange("output-interval", interval, dt, true, 1e6, true);

  mooring::MooringSystemConfig c = in.config;
  c.model = p.getText("model") == "catenary" ? mooring::MooringModel::QuasiStaticCatenary : mooring::MooringModel::LumpedMass;
  const hydro::HullState start = stateAt(motion, t0, dt);
  mooring::MooringSystem sys(c, start.pose);
  const int n = sys.lineCount();

  // initial condition: relax at the start pose until every fairlead tension is stationary
  SummaryWriter sum(ctx.outDir / "summary.ini", "IceBond mooring driver results (MoorDyn file " + file + ")");
  const auto& ic = in.initialConditions;
  if (c.model == mooring::MooringModel::LumpedMass && p.getText("initial-condition") == "yes") {
    std::vector<double> before(n, 0.0);
    double residual = INFINITY, t = 0.0;
    sys.wrench(start);
    for (int i = 0; i < n; ++i) before[i] = sys.topTension(i);
    while (t < ic.maximumTime) {
      const double step = std::min(ic.interval, ic.maximumTime - t);
      sys.settle(start.pose, step, 0.5);
      t += step;
      sys.wrench(start);
      residual = 0.0;
      for (int i = 0; i < n; ++i)
        residual = std::max(residual, std::abs(sys.topTension(i) - before[i]) / std::max(sys.topTension(i), 1e-300));
      for (int i = 0; i < n; ++i) before[i] = sys.topTension(i);
      if (residual < ic.threshold) break;
    }
    const bool converged = residual < ic.threshold;
    log << "mooring: initial condition " << (converged ? "converged" : "NOT converged") << " after " << t
        << " s of relaxation (dtIC " << ic.interval << " s, TmaxIC " << ic.maximumTime << " s"
        << (ic.given ? "" : ", MoorDyn-C defaults") << "): largest relative tension change over dtIC " << residual
        << " (threshIC " << ic.threshold << ")\n";
    sum.add("initial_condition_time_s", t);
    sum.add("initial_condition_residual", residual, "largest relative fairlead-tension change over the last dtIC");
    sum.add("initial_condition_converged", converged ? "true" : "false");
    if (!converged) log << "warning: the lines were not at rest at t = 0: raise TmaxIC in the file\n";
  }

  std::vector<std::string> cols = {"time_s", "surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (int i = 0; i < n; ++i) {
    char b[64];
    const int id = i < int(in.lineIds.size()) ? in.lineIds[i] : i + 1;
    std::snprintf(b, sizeof(b), "line%02d_", id);
    for (const char* q : {"tension_N", "Fx_N", "Fy_N", "Fz_N"}) cols.push_back(std::string(b) + q);
  }
  CsvWriter csv(ctx.outDir / "timeseries.csv", cols);
  std::optional<CsvWriter> nodes;
  if (nodeInterval > 0 && c.model == mooring::MooringModel::LumpedMass)
    nodes.emplace(ctx.outDir / "nodes.csv", std::vector<std::string>{"time_s", "line", "node", "x_m", "y_m", "z_m"});
  std::vector<double> row, maxTension(n, 0.0);
  auto sample = [&](const hydro::HullState& s) {
    sys.wrench(s);  // fairlead forces at this state (reuses the last line forces when advance ended here)
    row.assign({s.time});
    for (int k = 0; k < 6; ++k) row.push_back(k < 3 ? s.position(k) : s.position(k) * 180.0 / M_PI);
    const auto sols = c.model == mooring::MooringModel::QuasiStaticCatenary ? sys.staticSolutions(s.pose)
                                                                            : std::vector<mooring::CatenarySolution>{};
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      if (sys.failed(i)) {
      } else if (c.model == mooring::MooringModel::LumpedMass) {
        f = sys.line(i).endForce(mooring::LineEnd::B);
      } else {
        // the catenary's fairlead force on the vessel: H towards the anchor, V downwards
        const Eigen::Vector3d fl = sys.fairleadWorld(i, s.pose), a = c.lines[i].anchor;
        Eigen::Vector3d h(a.x() - fl.x(), a.y() - fl.y(), 0.0);
        h /= std::max(h.norm(), 1e-300);
        f = sols[i].horizontalForce * h - Eigen::Vector3d(0, 0, sols[i].verticalForce);
      }
      row.push_back(f.norm());
      row.push_back(f.x());
      row.push_back(f.y());
      row.push_back(f.z());
      maxTension[i] = std::max(maxTension[i], f.norm());
    }
    csv.row(row);
  };
  auto writeNodes = [&](double t) {
    if (!nodes) return;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < sys.line(i).nodeCount(); ++k) {
        const Eigen::Vector3d& x = sys.line(i).nodePosition(k);
        nodes->row({t, double(i + 1), double(k), x.x(), x.y(), x.z()});
      }
  };
  checkStepCount(duration, dt);
  const long steps = std::lround(duration / dt), perSample = std::max(1L, std::lround(interval / dt));
  const long perNodes = nodeInterval > 0 ? std::max(1L, std::lround(nodeInterval / dt)) : 0;
  Progress progress(ctx.log, "mooring", t0 + steps * dt, ctx.quiet, t0);
  hydro::HullState s = start;
  sample(s);
  writeNodes(s.time);
  for (long k = 1; k <= steps; ++k) {
    const hydro::HullState next = stateAt(motion, t0 + k * dt, dt);
    sys.advance(s, next, dt);
    s = next;
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(sys.topTension(i)))
        throw std::runtime_error("mooring: line " + std::to_string(i + 1) + " went non-finite at t = " +
                                 std::to_string(s.time) + " s (time step too large for the line? lower dtM in the file)");
    if (k % perSample == 0 || k == steps || pendingSignal() != 0) sample(s);
    if (pendingSignal() != 0) break;  // the run's summary covers the time simulated
    if (perNodes && k % perNodes == 0) writeNodes(s.time);
    progress.update(s.time);
  }
  progress.finish(s.time);
  sum.add("moordyn_file", file);
  sum.add("model", p.getText("model"));
  sum.add("motion", motionKind);
  sum.add("duration_s", s.time - t0);
  sum.add("line_time_step_s", sys.lineTimeStep(), "lumped-mass sub-step");
  for (int i = 0; i < n; ++i) {
    char b[64];
    std::snprintf(b, sizeof(b), "line%02d_max_tension_N", i < int(in.lineIds.size()) ? in.lineIds[i] : i + 1);
    sum.add(b, maxTension[i]);
  }
  log << "mooring: " << n << " lines, " << steps << " steps of " << dt << " s; wrote timeseries.csv"
      << (nodes ? ", nodes.csv" : "") << ", summary.ini\n";
  return 0;
}

const SceneRegistrar kMooringDriver(SceneDefinition{
    "mooring", "a MoorDyn v2 file with prescribed fairlead motion (sinusoids or a CSV): tensions, forces, nodes",
    declareMooringDriver, runMooringDriver});

}  // namespace
}  // namespace icebond::scenes
