#include "runtime/scene_registry.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "common/decimal.h"
#include "runtime/checkpoint.h"
#include "runtime/scene_common.h"
#include "runtime/stepped_scene.h"

namespace icebond::scenes {

SceneRegistry& SceneRegistry::instance() {
  static SceneRegistry registry;
  return registry;
}

void SceneRegistry::add(SceneDefinition scene) {
  if (findScene(scene.name)) throw std::logic_error("scene '" + scene.name + "' registered twice");
  m_scenes.push_back(std::move(scene));
  std::sort(m_scenes.begin(), m_scenes.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
}

void SceneRegistry::add(BenchDefinition bench) {
  if (findBench(bench.name)) throw std::logic_error("benchmark '" + bench.name + "' registered twice");
  m_benches.push_back(std::move(bench));
  std::sort(m_benches.begin(), m_benches.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
}

void SceneRegistry::add(CommandDefinition command) {
  if (findCommand(command.name)) throw std::logic_error("command '" + command.name + "' registered twice");
  m_commands.push_back(std::move(command));
}

const CommandDefinition* SceneRegistry::findCommand(const std::string& name) const {
  for (const auto& c : m_commands)
    if (c.name == name) return &c;
  return nullptr;
}

const SceneDefinition* SceneRegistry::findScene(const std::string& name) const {
  for (const auto& s : m_scenes)
    if (s.name == name) return &s;
  return nullptr;
}

const BenchDefinition* SceneRegistry::findBench(const std::string& name) const {
  for (const auto& b : m_benches)
    if (b.name == name) return &b;
  return nullptr;
}

std::vector<std::string> SceneRegistry::sceneNames() const {
  std::vector<std::string> n;
  for (const auto& s : m_scenes) n.push_back(s.name);
  return n;
}

std::vector<std::string> SceneRegistry::benchNames() const {
  std::vector<std::string> n;
  for (const auto& b : m_benches) n.push_back(b.name);
  return n;
}

namespace {
// A reused --out directory: the snapshots and the checkpoint of an earlier run would sit beside (or be
// resumed instead of) the new run's; they are removed, and the log says so.
void removeStaleOutputs(const std::filesystem::path& dir, std::ostream* log) {
  if (!std::filesystem::is_directory(dir)) return;
  int removed = 0;
  auto numbered = [](const std::string& name, const std::string& ext) {
    for (const char* stem : {"particles_", "scene_", "hull_", "mooring_", "bonds_", "breaks_"})
      if (name.rfind(stem, 0) == 0) return ext == ".vtu" || ext == ".vtp" || ext == ".vtm";
    return false;
  };
  for (const auto& folder : {dir, dir / "vtk"}) {
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      if (numbered(name, e.path().extension().string()) || name == "particles.pvd" || name == "scene.pvd" ||
          name == "checkpoint.bin") {
        std::filesystem::remove(e.path());
        ++removed;
      }
    }
  }
  if (removed && log)
    *log << "note: removed " << removed << " snapshot/checkpoint file(s) of an earlier run from " << dir.string() << "\n";
}
}  // namespace

namespace {
// The files by which a folder is known to hold a run, and the other outputs that --overwrite removes with them
// (snapshots: removeStaleOutputs).
const char* const kRunMarkers[] = {"scene.ini", "summary.ini", "timeseries.csv", "checkpoint.bin"};
const char* const kRunOutputs[] = {"scene.ini",           "summary.ini",       "statistics.ini",   "timeseries.csv",
                                   "broken_bonds.csv",    "checkpoint.bin",    "checkpoint.bin.tmp", "design.txt",
                                   "catenary_shape.csv",  "stiffness_6x6.csv", "offset_curve.csv", "nodes.csv",
                                   "arctic_spar_moordyn.dat"};

// A folder that holds a run is not reused silently: its files would be mixed with the new run's (a
// broken-bond log of another scene beside the new one), or a checkpointed run lost.
// (removeOld = false: only the refusal, nothing removed)
void claimOutputFolder(const std::filesystem::path& dir, bool overwrite, std::ostream* log,
                       const std::string& resumeCommand, bool removeOld = true) {
  if (!std::filesystem::is_directory(dir)) return;
  std::string found;
  for (const char* marker : kRunMarkers)
    if (std::filesystem::exists(dir / marker)) found += (found.empty() ? "" : ", ") + std::string(marker);
  if (found.empty()) return;
  if (!overwrite)
    throw ParameterError("--out " + dir.string() + " holds a run (" + found + "): continue it with `" +
                         resumeCommand + " " + dir.string() +
                         "`, give another --out, or give --overwrite to replace it");
  if (!removeOld) return;
  int removed = 0;
  for (const char* name : kRunOutputs) removed += std::filesystem::remove(dir / name) ? 1 : 0;
  if (log) *log << "note: --overwrite: removed " << removed << " output file(s) of the earlier run in " << dir.string() << "\n";
}
}  // namespace

void prepareRunFolder(const SceneDefinition& scene, const Parameters& params, const RunContext& context) {
  params.validateAll();
  claimOutputFolder(context.outDir, context.overwrite, context.log, context.resumeCommand);
  std::filesystem::create_directories(context.outDir);
  removeStaleOutputs(context.outDir, context.log);
  params.writeIni(context.outDir / "scene.ini", "IceBond " ICEBOND_VERSION " scene '" + scene.name + "'");
  {
    // the run's command-line options (not scene keys: --config does not read them back)
    std::ofstream ini(context.outDir / "scene.ini", std::ios::app);
    ini << "\n# command-line options of this run: --vtk-every " << context.vtkEvery << " --threads "
        << context.threads << " --checkpoint-every " << context.checkpointEvery << "\n";
  }
  if (context.vtkEvery > 0 && !scene.writesVtk && context.log)
    *context.log << "warning: scene '" << scene.name << "' writes no VTK snapshots: --vtk-every " << context.vtkEvery
                 << " has no effect\n";
}

int runScene(const SceneDefinition& scene, Parameters& params, const RunContext& context) {
  RunContext named = context;
  named.sceneName = scene.name;
  if (scene.makeStepped) {
    // every input is checked, the scene built, before the output folder is created or changed: a floater,
    // MoorDyn or domain error leaves no scene.ini and no empty CSVs (and --overwrite removes nothing)
    params.validateAll();
    claimOutputFolder(context.outDir, context.overwrite, context.log, context.resumeCommand,
                      /*removeOld=*/false);
    SignalGuard guard;  // from the start: an interrupt while building stops at step 0 with a checkpoint
    const std::unique_ptr<SteppedScene> stepped = scene.makeStepped();
    stepped->build(named);
    prepareRunFolder(scene, params, context);
    return runBuiltSteppedScene(*stepped, named);
  }
  prepareRunFolder(scene, params, context);
  SignalGuard guard;
  const int code = scene.run(named);
  if (pendingSignal() != 0) {
    std::cerr << "icebond: " << (pendingSignal() == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)")
              << ": the outputs in " << context.outDir.string() << " cover the time simulated so far\n";
    return 128 + pendingSignal();
  }
  return code;
}

const SceneDefinition& findSceneOrThrow(const std::string& name) {
  const auto& reg = SceneRegistry::instance();
  if (const auto* scene = reg.findScene(name)) return *scene;
  std::string known;
  for (const auto& n : reg.sceneNames()) known += (known.empty() ? "" : ", ") + n;
  throw ParameterError("unknown scene '" + name + "' (scenes: " + known + ")");
}

void checkRunOptions(const SceneDefinition& scene, int vtkEvery, int threads, double checkpointEvery) {
  if (vtkEvery < 0)
    throw ParameterError("parameter 'vtk-every' = " + std::to_string(vtkEvery) + " must be >= 0");
  if (threads < 0) throw ParameterError("parameter 'threads' = " + std::to_string(threads) + " must be >= 0");
  if (!(checkpointEvery >= 0.0 && checkpointEvery < 1e12))
    throw ParameterError("parameter 'checkpoint-every' = " + std::to_string(checkpointEvery) +
                         " s is out of range: allowed [0, 1e12)");
  if (checkpointEvery > 0 && !scene.makeStepped)
    throw ParameterError("scene '" + scene.name + "' cannot be checkpointed (--checkpoint-every)");
}

int resumeRun(const std::filesystem::path& dir, const ResumeOptions& options) {
  if (options.threads < 0)
    throw ParameterError("parameter 'threads' = " + std::to_string(options.threads) + " must be >= 0");
  // the header names the scene and the thread count; resumeSteppedScene reads and checks the whole file
  const CheckpointHeader header = readCheckpointHeader(checkpointPath(dir));
  const auto* scene = SceneRegistry::instance().findScene(header.scene);
  if (!scene || !scene->makeStepped)
    throw CheckpointError("checkpoint of scene '" + header.scene + "', which this IceBond cannot resume");
  Parameters params;
  scene->declare(params);
  const std::filesystem::path ini = dir / "scene.ini";
  params.loadIni(ini);
  if (options.duration && options.stability)
    throw ParameterError("resume: --stability reports and writes nothing; it takes no --duration");
  if (options.duration && !(std::isfinite(*options.duration) && *options.duration > 0))
    throw ParameterError("parameter 'duration' = " + std::to_string(*options.duration) +
                         " s is out of range: allowed (0, inf), and at least the checkpoint's time");
  std::function<void()> rewriteSceneIni;
  if (options.duration) {
    params.set("duration", formatShortest(*options.duration));
    params.validateAll();
    // keep scene.ini the record of the run: the new duration, and the scene's derived notes (written once
    // the checkpoint has been checked against the run: a refused resume leaves scene.ini as it was)
    rewriteSceneIni = [&params, ini, name = scene->name] {
      std::ifstream old(ini);
      std::string line, derived;
      bool inDerived = false;
      while (std::getline(old, line)) {
        if (line.rfind("# derived", 0) == 0) inDerived = true;
        if (inDerived) derived += line + "\n";
      }
      old.close();
      params.writeIni(ini, "IceBond " ICEBOND_VERSION " scene '" + name + "' (duration extended by resume)");
      std::ofstream(ini, std::ios::app) << "\n" << derived;
    };
  }
  params.validateAll();
  const int threads = options.threads > 0 ? options.threads : header.threads;
  setThreadCount(threads);
  requireThreadsCanStart(threads);
  RunContext ctx{params, dir, 0, threads, options.quiet, options.log, 0.0, scene->name, options.stability};
  ctx.onResumeAccepted = rewriteSceneIni;
  ctx.resumeCommand = options.resumeCommand;
  auto stepped = scene->makeStepped();
  return resumeSteppedScene(*stepped, ctx);
}

int sceneMain(int argc, char** argv, const std::string& sceneName, const SceneMainOptions& options) {
  const std::string program = argc > 0 ? argv[0] : sceneName;
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    const SceneDefinition& scene = findSceneOrThrow(sceneName);
    Parameters params;
    scene.declare(params);
    if (command == "help") {
      params.printHelp(std::cout);
      return 0;
    }
    if (command == "resume" && (argc == 3 || argc == 4)) {
      ResumeOptions o;
      o.log = &std::cout;
      o.resumeCommand = program + " resume";
      if (argc == 4) {
        double duration = 0.0;
        if (parseDecimal(argv[3], duration) != DecimalParse::Ok)
          throw ParameterError(std::string("parameter 'duration' = ") + argv[3] + " is not a number");
        o.duration = duration;
      }
      return resumeRun(argv[2], o);
    }
    if (command != "run" || argc < 3) {
      std::cerr << "usage: " << program << " run DIR [key=value ...] | resume DIR [DURATION] | help\n";
      return 2;
    }
    for (int k = 3; k < argc; ++k) params.setAssignment(argv[k]);
    checkRunOptions(scene, options.vtkEvery, 0, options.checkpointEvery);
    RunContext ctx{params, argv[2]};
    ctx.vtkEvery = options.vtkEvery;
    ctx.log = &std::cout;
    ctx.checkpointEvery = options.checkpointEvery;
    ctx.resumeCommand = program + " resume";
    return runScene(scene, params, ctx);
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  }
}

}  // namespace icebond::scenes
