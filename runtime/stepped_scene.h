#pragma once
// A scene as an object (STYLE.md, "Scenes that grow"): build, step, record, summary, and the state to
// save. runSteppedScene() owns the time loop around it: output samples, progress with ETA, checkpoints
// every N simulated seconds, SIGINT/SIGTERM (checkpoint, flush, summary, one line saying how to resume,
// non-zero exit), and `icebond resume DIR`, which rebuilds the scene from DIR/scene.ini, loads the
// checkpoint, truncates the outputs to the recorded offsets and continues, bitwise as if the run had
// never stopped (same thread count).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/state_stream.h"
#include "runtime/scene_registry.h"

namespace icebond::scenes {

class SteppedScene {
 public:
  virtual ~SteppedScene() = default;
  // Builds the world from ctx.params (deterministic: a resumed run rebuilds the same constants).
  virtual void build(const RunContext& ctx) = 0;
  // Opens the outputs: fresh (headers written) or, on resume, for appending to the truncated files.
  virtual void openOutputs(const RunContext& ctx, bool append) = 0;
  virtual double timeStep() const = 0;        // [s]
  virtual double duration() const = 0;        // simulated time of the whole run [s]
  virtual double outputInterval() const = 0;  // [s]
  virtual double time() const = 0;            // [s]
  // One internal step (and whatever the scene accumulates per step).
  virtual void step() = 0;
  // One output sample, averaging over the last stepsInInterval steps (0 at t = 0).
  virtual void record(long stepsInInterval) = 0;
  // True once the scene has what it runs for (the loop then ends early, as a complete run).
  virtual bool finished() const { return false; }
  // Throws std::runtime_error with a diagnostic when the state is non-finite or blown up.
  virtual void checkHealth() const = 0;
  // Extra text for progress lines (particle counts, loads).
  virtual std::string progressText() const { return ""; }
  // Files that grow during the run; a resume truncates them to their size at the checkpoint.
  virtual std::vector<std::filesystem::path> growingOutputs() const = 0;
  virtual void flushOutputs() = 0;
  // summary.ini (complete = false: the run stopped early; the file says so).
  virtual void writeSummary(const RunContext& ctx, bool complete) = 0;
  // The exit code of a run that reached its duration (non-zero: the scene could not measure what it
  // reports, and its summary says so).
  virtual int completedExitCode() const { return 0; }
  virtual void saveState(StateWriter& out) const = 0;
  virtual void loadState(StateReader& in) = 0;
  // `icebond resume DIR --stability`: the time-step stability of the current state (default: none)
  virtual void reportStability(std::ostream& out) { out << "this scene has no stability report\n"; }
};

// Runs a scene from t = 0 into ctx.outDir. Returns the exit code (0; 130/143 after SIGINT/SIGTERM).
int runSteppedScene(SteppedScene& scene, const RunContext& ctx);
// The same for a scene already built (runScene builds it before it writes anything, so that a bad input
// leaves no output folder); the caller holds the SignalGuard.
int runBuiltSteppedScene(SteppedScene& scene, const RunContext& ctx);
// Continues the run in ctx.outDir from its checkpoint (the scene built from the run's scene.ini, whose
// duration may have been extended).
int resumeSteppedScene(SteppedScene& scene, const RunContext& ctx);

// Steps a scene from t = 0 to its end in memory (outputs as the scene opened them; no checkpoint, no
// summary): record(0), then the loop's steps, health checks and samples; a pending SIGINT/SIGTERM
// stops it after the step in progress.
void stepThrough(SteppedScene& scene, std::ostream* log, bool quiet, const std::string& label);

// The checkpoint of a run directory.
std::filesystem::path checkpointPath(const std::filesystem::path& outDir);

}  // namespace icebond::scenes
