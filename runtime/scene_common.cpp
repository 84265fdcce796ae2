#include "runtime/scene_common.h"

#include <sys/statvfs.h>

#include <cmath>
#include <csignal>
#include <system_error>
#include <thread>
#include <vector>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ice/lattice_stability.h"

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

namespace icebond::scenes {

void declareMaterial(Parameters& p, const std::string& prefix, const ice::Material& d) {
  // "plane (default: ice) Young's modulus": the key's object first, its default material second
  const std::string what = prefix + " (default: " + d.name + ")";
  p.positive(prefix + "-youngs-modulus", d.youngsModulus, "Pa", what + " Young's modulus");
  p.real(prefix + "-poisson-ratio", d.poissonRatio, "-", what + " Poisson ratio", -1.0, 0.5, false, false);
  p.positive(prefix + "-density", d.density, "kg/m^3", what + " density");
  p.real(prefix + "-restitution", d.restitution, "-", what + " coefficient of restitution", ice::kMinRestitution, 1.0, true,
         true);
  p.real(prefix + "-friction", d.friction, "-", what + " Coulomb friction coefficient", 0.0, 10.0);
}

ice::Material readMaterial(const Parameters& p, const std::string& prefix, const std::string& name) {
  ice::Material m;
  m.name = name;
  m.youngsModulus = p.getReal(prefix + "-youngs-modulus");
  m.poissonRatio = p.getReal(prefix + "-poisson-ratio");
  m.density = p.getReal(prefix + "-density");
  m.restitution = p.getReal(prefix + "-restitution");
  m.friction = p.getReal(prefix + "-friction");
  m.validate();
  return m;
}

void declareRestitutionModel(Parameters& p) {
  p.text("restitution-model", "exact-hertz",
         "how damping follows from restitution: exact-hertz (rebounds with e), linear-spring (the seed paper's and "
         "LIGGGHTS' closed-form beta, repulsive force only) or liggghts (LIGGGHTS' defaults: that beta, a normal force "
         "that may pull at the end of a contact (limitForce off), and its tangential rule: the spring force alone meets "
         "the Coulomb cap, no damping while sliding)",
         {"exact-hertz", "linear-spring", "liggghts"});
}

ice::RestitutionModel readRestitutionModel(const Parameters& p) {
  const std::string m = p.getText("restitution-model");
  return m == "linear-spring" ? ice::RestitutionModel::LinearSpringClosedForm
         : m == "liggghts"    ? ice::RestitutionModel::LiggghtsUnclipped
                              : ice::RestitutionModel::ExactHertz;
}

Progress::Progress(std::ostream* out, std::string label, double endTime, bool quiet, double startTime)
    : m_out(out), m_label(std::move(label)), m_endTime(endTime), m_quiet(quiet), m_startTime(startTime),
      m_start(std::chrono::steady_clock::now()), m_last(m_start) {}

void Progress::update(double time, const std::string& extra) {
  if (m_quiet || !m_out) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - m_last).count() < 5.0) return;
  m_last = now;
  const double elapsed = std::chrono::duration<double>(now - m_start).count();
  const double fraction = m_endTime > 0 ? time / m_endTime : 1.0;
  // ETA from this run's own pace (a resumed run starts the clock at its start time)
  const double done = time - m_startTime, left = m_endTime - time;
  const double eta = done > 0 ? elapsed * left / done : 0.0;
  const double perHour = elapsed > 0 ? 3600.0 * done / elapsed : 0.0;
  std::ostringstream line;  // own stream: the caller's formatting stays untouched
  line << "[" << m_label << "] t = " << std::fixed << std::setprecision(3) << time << " / " << m_endTime << " s ("
       << std::setprecision(1) << 100.0 * fraction << " %), elapsed " << elapsed << " s, eta " << eta << " s, "
       << std::setprecision(2) << perHour << " sim s per wall h"
       << (extra.empty() ? "" : ", " + extra) << "\n";
  *m_out << line.str();
  m_out->flush();
}

void Progress::finish(double time) {
  if (m_quiet || !m_out) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  *m_out << "[" << m_label << "] done: t = " << time << " s in " << elapsed << " s wall\n";
}

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void onSignal(int sig) { g_signal = sig; }
}  // namespace

SignalGuard::SignalGuard() {
  g_signal = 0;
  m_int = std::signal(SIGINT, onSignal);
  m_term = std::signal(SIGTERM, onSignal);
}
SignalGuard::~SignalGuard() {
  std::signal(SIGINT, m_int);
  std::signal(SIGTERM, m_term);
}
int pendingSignal() { return int(g_signal); }
void requestStop(int signal) { g_signal = signal; }

namespace {
std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void checkMemoryEstimate(double particles, double bytesPerParticle, const std::string& cause) {
  const double need = particles * bytesPerParticle;
  double available = 0.0;
  std::ifstream info("/proc/meminfo");
  for (std::string key; info >> key;) {
    double kb = 0;
    info >> kb;
    if (key == "MemAvailable:") available = kb * 1024.0;
    info.ignore(256, '\n');
  }
  if (!(particles < 2e9))
    throw ParameterError(cause + ": about " + formatNumber(particles) + " particles; at most 2e9 are possible");
  if (available > 0 && need > 0.8 * available)
    throw ParameterError(cause + ": about " + formatNumber(particles) + " particles, " + formatNumber(need / 1e9) +
                         " GB, more than 80 % of the " + formatNumber(available / 1e9) +
                         " GB of memory available; make the domain smaller or the particles larger");
}

void checkDiskEstimate(const std::filesystem::path& dir, double bytes, const std::string& cause) {
  struct statvfs fs {};
  if (statvfs(dir.c_str(), &fs) != 0) return;
  const double free = double(fs.f_bavail) * double(fs.f_frsize);
  if (bytes > free)
    throw ParameterError(cause + ": about " + formatNumber(bytes / 1e9) + " GB, more than the " +
                         formatNumber(free / 1e9) + " GB free under " + dir.string() +
                         "; shorten the run, sample less often, or write elsewhere (--out)");
}

void runSampled(btx::IceWorld& world, double endTime, double sampleInterval, const RunContext& ctx,
                const std::string& label, const std::function<void(btx::IceWorld&)>& sample) {
  const double dt = world.config().timeStep;
  requireStepsFor(endTime, dt);
  const long totalSteps = std::lround(endTime / dt);
  const long stepsPerSample = std::max(1L, std::lround(sampleInterval / dt));
  Progress progress(ctx.log, label, endTime, ctx.quiet);
  sample(world);
  for (long s = 1; s <= totalSteps; ++s) {
    world.step();
    if (pendingSignal() != 0) {  // the step is finished: its sample, then stop
      world.particles().checkFinite(world.time());
      sample(world);
      break;
    }
    if (s % stepsPerSample == 0 || s == totalSteps) {
      world.particles().checkFinite(world.time());
      sample(world);
      progress.update(world.time());
    }
  }
  progress.finish(world.time());
}

void setThreadCount(int threads) {
#ifdef ICEBOND_HAVE_OPENMP
  // more threads than the machine has only share its cores, and the loops' barriers then wait on
  // descheduled threads: say so, but run (the user may know better, e.g. a bench of oversubscription)
  const int hardware = omp_get_num_procs();
  if (threads > hardware)
    std::cerr << "icebond: warning: --threads " << threads << " is more than this machine's " << hardware
              << " hardware threads; the run will be slower than with --threads " << hardware << "\n";
  if (threads > 0) omp_set_num_threads(threads);
#else
  (void)threads;
#endif
}

void requireThreadsCanStart(int threads) {
#ifdef ICEBOND_HAVE_OPENMP
  // tried before any output: the OpenMP runtime itself aborts the process when it cannot create its
  // team (a process limit, ulimit -u), with its own message and mid-run
  const int team = threads > 0 ? threads : omp_get_max_threads();
  std::vector<std::thread> trial;
  trial.reserve(std::size_t(std::max(team - 1, 0)));
  std::string failure;
  try {
    for (int k = 1; k < team; ++k) trial.emplace_back([] {});
  } catch (const std::system_error& e) {
    failure = e.what();
  }
  const std::size_t made = trial.size();
  for (auto& t : trial) t.join();
  if (!failure.empty())
    throw ParameterError("parameter 'threads' = " + std::to_string(team) + ": the system refused to create thread " +
                         std::to_string(made + 2) + " of " + std::to_string(team) + " (" + failure +
                         "); give fewer threads or raise the process limit (ulimit -u)");
#else
  (void)threads;
#endif
}

int threadCount() {
#ifdef ICEBOND_HAVE_OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

void adviseTimeStep(const btx::IceWorld& world, double referenceSpeed, const RunContext& ctx) {
  const ice::TimeStepAdvice a = world.particles().timeStepAdvice(referenceSpeed);
  if (a.recommendedStep <= 0) return;
  const double dt = world.config().timeStep;
  if (dt > kRefusedAboveAdvice * a.recommendedStep) {
    std::ostringstream m;
    m << "parameter 'dt' = " << dt << " s is " << dt / a.recommendedStep << " x the advised step " << a.recommendedStep
      << " s (Rayleigh step " << a.rayleighStep << " s x 0.2, Hertz contact " << a.contactDuration << " s at "
      << referenceSpeed << " m/s / 20): the contacts would blow up; allowed up to " << kRefusedAboveAdvice << " x it";
    throw ParameterError(m.str());
  }
  if (ctx.log && dt > a.recommendedStep) {
    *ctx.log << "warning: dt = " << dt << " s exceeds the advised step " << a.recommendedStep
             << " s (Rayleigh step " << a.rayleighStep << " s x 0.2, Hertz contact " << a.contactDuration
             << " s at " << referenceSpeed << " m/s / 20); results may be inaccurate or unstable\n";
  }
}

void checkStepCount(double duration, double dt) {
  const double steps = duration / dt;
  if (steps > kMaxRunSteps) {
    std::ostringstream m;
    m << "parameter 'duration' = " << duration << " s at dt = " << dt << " s would take " << steps
      << " steps; allowed at most " << kMaxRunSteps << " (weeks of wall time): shorten 'duration' or raise 'dt'";
    throw ParameterError(m.str());
  }
}

void requireStepsFor(double duration, double dt) {
  checkStepCount(duration, dt);
  // a run of no step would report its initial state as a result
  if (std::lround(duration / dt) < 1)
    throw ParameterError("parameter 'duration' = " + formatNumber(duration) + " s is shorter than one time step (dt = " +
                         formatNumber(dt) + " s): the run would take no step");
}

void checkLatticeTimeStep(double dt, double limit, std::ostream* log) {
  std::ostringstream m;
  m << "parameter 'dt' = " << dt << " s against the bonded lattice's stability limit " << limit << " s (its stiffest mode)";
  if (dt >= limit) {
    m << ": the run would blow up; use dt < " << limit << " s, or dt = 0 for the derived step";
    throw ParameterError(m.str());
  }
  if (dt > ice::kStableStepFraction * limit && log)
    *log << "warning: " << m.str() << ": above the advised " << ice::kStableStepFraction
         << " of it, contacts and fast spins have little margin\n";
}

}  // namespace icebond::scenes
