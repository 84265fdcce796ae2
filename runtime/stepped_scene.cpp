#include "runtime/stepped_scene.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>
#include <sstream>

#include "common/decimal.h"
#include "runtime/checkpoint.h"
#include "runtime/scene_common.h"

namespace icebond::scenes {

namespace {

struct DriverState {
  long step = 0;                 // internal steps done
  double nextCheckpoint = 0.0;   // [s]
  std::vector<std::uint64_t> offsets;  // byte sizes of the growing outputs at the checkpoint
};

void writeRunCheckpoint(SteppedScene& scene, const RunContext& ctx, const std::string& sceneName,
                        const DriverState& d) {
  scene.flushOutputs();
  StateWriter w;
  w.tag("driver");
  w.write(std::int64_t(d.step));
  w.write(d.nextCheckpoint);
  w.write(std::int32_t(ctx.vtkEvery));
  w.write(ctx.checkpointEvery);
  // the run's parameters (but its duration, which a resume may extend): a resume refuses a scene.ini
  // edited in any of them
  std::uint64_t keys = 0;
  for (const auto& [key, spec] : ctx.params.specs()) keys += key != "duration";
  w.write(keys);
  for (const auto& [key, spec] : ctx.params.specs())
    if (key != "duration") {
      w.writeString(key);
      w.writeString(spec.value);
    }
  const auto files = scene.growingOutputs();
  w.write(std::uint64_t(files.size()));
  for (const auto& f : files) {
    std::error_code ec;
    const auto size = std::filesystem::exists(f, ec) ? std::filesystem::file_size(f, ec) : 0;
    w.writeString(f.filename().string());
    w.write(std::uint64_t(ec ? 0 : size));
  }
  scene.saveState(w);
  CheckpointHeader h;
  h.icebondVersion = ICEBOND_VERSION;
  h.scene = sceneName;
  h.threads = threadCount();
  writeCheckpoint(checkpointPath(ctx.outDir), h, w.bytes());
}

// The steps after `fromStep` to the scene's end: each sample (every output interval, and the last step)
// gets the health check, the record, the progress line, then `afterSample(step)`. A pending
// SIGINT/SIGTERM stops it after the step in progress. Returns the last step done.
template <class AfterSample>
long stepLoop(SteppedScene& scene, Progress& progress, long fromStep, AfterSample&& afterSample) {
  const double dt = scene.timeStep();
  const long totalSteps = std::lround(scene.duration() / dt);
  const long stepsPerSample = std::max(1L, std::lround(scene.outputInterval() / dt));
  long s = fromStep;
  while (s < totalSteps && !scene.finished() && pendingSignal() == 0) {
    scene.step();
    ++s;
    if (s % stepsPerSample == 0 || s == totalSteps) {
      scene.checkHealth();
      scene.record(s % stepsPerSample == 0 ? stepsPerSample : s % stepsPerSample);
      progress.update(scene.time(), scene.progressText());
      afterSample(s);
    }
  }
  return s;
}

int advance(SteppedScene& scene, const RunContext& ctx, DriverState d, const std::string& sceneName) {
  const double dt = scene.timeStep();
  Progress progress(ctx.log, sceneName, scene.duration(), ctx.quiet, scene.time());
  d.step = stepLoop(scene, progress, d.step, [&](long step) {
    d.step = step;
    if (ctx.checkpointEvery > 0 && scene.time() >= d.nextCheckpoint - 1e-9 * dt) {
      while (d.nextCheckpoint <= scene.time() + 1e-9 * dt) d.nextCheckpoint += ctx.checkpointEvery;
      writeRunCheckpoint(scene, ctx, sceneName, d);
    }
  });
  const int exitCode = pendingSignal() != 0 ? 128 + int(pendingSignal()) : 0;
  if (exitCode != 0) {
    writeRunCheckpoint(scene, ctx, sceneName, d);  // flushes the outputs
    scene.writeSummary(ctx, false);
    std::cerr << "icebond: " << (exitCode == 128 + SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)")
              << " at t = " << scene.time() << " s; checkpoint written; continue with: " << ctx.resumeCommand
              << " " << ctx.outDir.string() << "\n";
    return exitCode;
  }
  progress.finish(scene.time());
  scene.flushOutputs();
  if (ctx.checkpointEvery > 0) writeRunCheckpoint(scene, ctx, sceneName, d);  // a later resume can extend the run
  scene.writeSummary(ctx, true);
  return scene.completedExitCode();
}

// The time loop; a run that blows up (or fails otherwise) keeps every output written so far, and its
// summary says what it covers.
int loop(SteppedScene& scene, const RunContext& ctx, const DriverState& d) {
  try {
    return advance(scene, ctx, d, ctx.sceneName);
  } catch (...) {
    scene.flushOutputs();
    scene.writeSummary(ctx, false);
    throw;
  }
}

}  // namespace

void stepThrough(SteppedScene& scene, std::ostream* log, bool quiet, const std::string& label) {
  Progress progress(log, label, scene.duration(), quiet, scene.time());
  scene.record(0);
  stepLoop(scene, progress, 0, [](long) {});
  progress.finish(scene.time());
}

std::filesystem::path checkpointPath(const std::filesystem::path& outDir) { return outDir / "checkpoint.bin"; }

int runSteppedScene(SteppedScene& scene, const RunContext& ctx) {
  SignalGuard guard;  // from the start: an interrupt while building stops at step 0 with a checkpoint
  scene.build(ctx);
  return runBuiltSteppedScene(scene, ctx);
}

int runBuiltSteppedScene(SteppedScene& scene, const RunContext& ctx) {
  scene.openOutputs(ctx, false);
  DriverState d;
  d.nextCheckpoint = ctx.checkpointEvery;
  scene.record(0);
  return loop(scene, ctx, d);
}

int resumeSteppedScene(SteppedScene& scene, const RunContext& ctx) {
  CheckpointHeader h;
  const std::string payload = readCheckpoint(checkpointPath(ctx.outDir), h);
  if (h.scene != ctx.sceneName)
    throw CheckpointError("checkpoint of scene '" + h.scene + "', but the run directory's scene is '" + ctx.sceneName + "'");
  SignalGuard guard;
  if (h.threads != threadCount() && ctx.log)
    *ctx.log << "warning: the run used " << h.threads << " threads and resumes on " << threadCount()
             << ": results agree to round-off, not bitwise (give --threads " << h.threads << " for bitwise)\n";
  scene.build(ctx);
  StateReader r(payload);
  r.expectTag("driver");
  DriverState d;
  d.step = long(r.read<std::int64_t>());
  d.nextCheckpoint = r.read<double>();
  const int vtkEvery = r.read<std::int32_t>();
  const double checkpointEvery = r.read<double>();
  const std::uint64_t keys = r.read<std::uint64_t>();
  for (std::uint64_t k = 0; k < keys; ++k) {
    const std::string key = r.readString(), value = r.readString();
    if (!ctx.params.has(key))
      throw CheckpointError("the checkpoint's run has parameter '" + key + "', which this scene does not know");
    if (ctx.params.getText(key) != value)
      throw ParameterError("parameter '" + key + "' = " + ctx.params.getText(key) + " in " +
                           (ctx.outDir / "scene.ini").string() + " differs from the checkpointed run's " + value +
                           ": the rest of the run would be another run. Restore it, or start a new run (only "
                           "'duration' may change, with resume --duration)");
  }
  const auto files = scene.growingOutputs();
  r.expectCount("output files", files.size());
  for (const auto& f : files) {
    const std::string name = r.readString();
    const std::uint64_t size = r.read<std::uint64_t>();
    if (name != f.filename().string())
      throw CheckpointError("checkpoint lists output '" + name + "' where the scene writes '" + f.filename().string() + "'");
    d.offsets.push_back(size);
  }
  scene.loadState(r);
  if (r.remaining() != 0) throw CheckpointError("checkpoint has " + std::to_string(r.remaining()) + " unread bytes");
  if (ctx.stabilityReport) {  // nothing is written: the outputs stay as they are
    scene.reportStability(ctx.log ? *ctx.log : std::cout);
    return 0;
  }
  if (scene.duration() < scene.time() - 1e-9 * scene.timeStep())
    throw ParameterError("parameter 'duration' = " + formatShortest(scene.duration()) +
                         " s is shorter than the checkpoint's time " + formatShortest(scene.time()) +
                         " s: allowed [" + formatShortest(scene.time()) + ", inf)");
  if (ctx.onResumeAccepted) ctx.onResumeAccepted();
  // outputs back to what they held at the checkpoint
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::error_code ec;
    const auto size = std::filesystem::exists(files[k], ec) ? std::filesystem::file_size(files[k], ec) : 0;
    if (size < d.offsets[k])
      throw CheckpointError("output '" + files[k].string() + "' holds " + std::to_string(size) +
                            " bytes, fewer than the " + std::to_string(d.offsets[k]) + " it had at the checkpoint");
    std::filesystem::resize_file(files[k], d.offsets[k]);
  }
  RunContext resumed = ctx;
  resumed.vtkEvery = vtkEvery;
  resumed.checkpointEvery = checkpointEvery;
  scene.openOutputs(resumed, true);
  if (ctx.log)
    *ctx.log << ctx.sceneName << ": resumed at t = " << scene.time() << " s (step " << d.step << ") from "
             << checkpointPath(ctx.outDir).string() << "\n";
  return loop(scene, resumed, d);
}

}  // namespace icebond::scenes
