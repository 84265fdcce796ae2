#pragma once
// Pieces shared by scenes: material parameters, progress reporting, the sampled time loop.
#include <chrono>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

#include "bullet_ext/ice_world.h"
#include "ice/material.h"
#include "runtime/parameters.h"
#include "runtime/scene_registry.h"

namespace icebond::scenes {

// Declares prefix-youngs-modulus, -poisson-ratio, -density, -restitution, -friction with the
// material's values as defaults ("ice-youngs-modulus" ...).
void declareMaterial(Parameters& p, const std::string& prefix, const ice::Material& defaults);
ice::Material readMaterial(const Parameters& p, const std::string& prefix, const std::string& name);
// "exact-hertz" | "linear-spring" (the seed paper's closed-form beta)
void declareRestitutionModel(Parameters& p);
ice::RestitutionModel readRestitutionModel(const Parameters& p);

// SIGINT/SIGTERM during a run: the handlers record the signal; loops finish their step, write what
// they have (complete CSV rows, summary.ini for the time simulated) and stop; the run then exits
// 128 + signal with one line. Installed for the guard's lifetime, the previous handlers restored.
class SignalGuard {
 public:
  SignalGuard();
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  void (*m_int)(int);
  void (*m_term)(int);
};
int pendingSignal();  // the signal received during the current guard (0: none)
// As if `signal` had arrived during the current guard: the run stops after its step, as on Ctrl-C
// (the Python module stops a run this way when its progress callback raises).
void requestStop(int signal);

// Prints a progress line at most every few seconds of wall time.
class Progress {
 public:
  // startTime: the simulated time the run (or its resumption) starts from [s].
  Progress(std::ostream* out, std::string label, double endTime, bool quiet, double startTime = 0.0);
  void update(double time, const std::string& extra = "");
  void finish(double time);

 private:
  std::ostream* m_out;
  std::string m_label;
  double m_endTime;
  bool m_quiet;
  double m_startTime;
  std::chrono::steady_clock::time_point m_start, m_last;
};

// Steps the world to endTime, calling sample(world) at t = 0 and every sampleInterval (and at the
// end). A non-finite state stops the loop with std::runtime_error after the last good sample.
void runSampled(btx::IceWorld& world, double endTime, double sampleInterval, const RunContext& ctx,
                const std::string& label, const std::function<void(btx::IceWorld&)>& sample);

// Before allocating: stops with a ParameterError naming `cause` (the keys that set the size) when
// `particles` particles with `bytesPerParticle` each (bonds and lists included) would need more than
// 80 % of the memory available now (/proc/meminfo MemAvailable; skipped where it cannot be read).
// 961 B per particle is a bonded sheet's measured figure (docs/bonds.md, "Memory").
constexpr double kBondedSheetBytesPerParticle = 961.0;
void checkMemoryEstimate(double particles, double bytesPerParticle, const std::string& cause);

// Before writing: stops with a ParameterError naming `cause` when `bytes` of output would not fit in
// the space left on the file system of `dir` (statvfs; skipped where it cannot be read).
void checkDiskEstimate(const std::filesystem::path& dir, double bytes, const std::string& cause);

// OpenMP threads: set (threads > 0; 0 keeps the default) and the count in force (1 without OpenMP).
void setThreadCount(int threads);
// Creates the team's threads once (threads > 0, else the default count) and throws a ParameterError naming
// 'threads' when the system refuses one, before anything is written (OpenMP would abort mid-run).
void requireThreadsCanStart(int threads);
int threadCount();

// Warns on ctx.log when dt exceeds the particle time-step advice, and refuses it (ParameterError naming
// 'dt') above kRefusedAboveAdvice times the advice.
constexpr double kRefusedAboveAdvice = 10.0;
void adviseTimeStep(const btx::IceWorld& world, double referenceSpeed, const RunContext& ctx);

// The most steps a run may take (weeks of wall time at the measured rates: docs and README); a longer
// run is refused before its first step (ParameterError naming 'duration' and 'dt').
constexpr double kMaxRunSteps = 1e9;
void checkStepCount(double duration, double dt);
// checkStepCount, and at least one step (a run of none would report its initial state as a result).
void requireStepsFor(double duration, double dt);

// A dt the user gave against the bonded lattice's computed stability limit (ice/lattice_stability.h):
// refused (ParameterError naming 'dt') at or above the limit, where the undamped lattice blows up;
// warned on `log` above ice::kStableStepFraction of it.
void checkLatticeTimeStep(double dt, double limit, std::ostream* log);

}  // namespace icebond::scenes
