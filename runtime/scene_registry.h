#pragma once
// Built-in scenes and benchmarks. Each scene file registers itself with a static SceneRegistrar, so
// the CLI, the tests and the benchmarks run the same scene code (Box2D's shared-samples habit).
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/parameters.h"

namespace icebond::scenes {

// What a run gets: resolved parameters, output folder, options common to every scene.
struct RunContext {
  const Parameters& params;
  std::filesystem::path outDir;
  int vtkEvery = 0;     // write particle snapshots every N output samples (0: never)
  int threads = 0;      // OpenMP threads (0: default)
  bool quiet = false;   // no progress lines
  std::ostream* log = nullptr;  // progress and summaries (never null when run by the CLI)
  double checkpointEvery = 0.0;  // simulated seconds between checkpoints (0: only on SIGINT/SIGTERM)
  std::string sceneName{};       // the scene being run (checkpoints name it)
  bool stabilityReport = false;  // resume: report the checkpointed state's stability limit and stop
  bool overwrite = false;        // run: replace the run in outDir (else a folder holding one is refused)
  // resume: called once the checkpoint has been checked against the run (before any output changes)
  std::function<void()> onResumeAccepted = nullptr;
  // what the interrupt message and the refusal of a folder holding a run tell the user to run, with DIR
  // after it (a program of one's own that resumes its scenes names itself)
  std::string resumeCommand = "icebond resume";
};

class SteppedScene;

struct SceneDefinition {
  std::string name;
  std::string summary;
  std::function<void(Parameters&)> declare;      // declare every parameter with its default
  std::function<int(const RunContext&)> run;     // returns the process exit code
  // Scenes written as objects (runtime/stepped_scene.h) can be checkpointed and resumed.
  std::function<std::unique_ptr<SteppedScene>()> makeStepped = nullptr;
  bool writesVtk = false;  // honours --vtk-every (others warn that it has no effect)
};

// A benchmark run by `icebond bench NAME --particles N --steps S [--threads T]`.
struct BenchArgs {
  long particles = 30000;
  long steps = 2000;
  int threads = 0;
  std::ostream* log = nullptr;
};
struct BenchDefinition {
  std::string name;
  std::string summary;
  std::function<int(const BenchArgs&)> run;  // prints `particle_steps_per_s=<value>` last
};

// An extra CLI subcommand (`icebond NAME args...`), e.g. calibrate. Gets the arguments after NAME.
struct CommandDefinition {
  std::string name;
  std::string summary;
  std::function<int(const std::vector<std::string>& args)> run;
};

class SceneRegistry {
 public:
  static SceneRegistry& instance();
  void add(SceneDefinition scene);
  void add(BenchDefinition bench);
  void add(CommandDefinition command);
  const CommandDefinition* findCommand(const std::string& name) const;
  const std::vector<CommandDefinition>& commands() const { return m_commands; }
  const SceneDefinition* findScene(const std::string& name) const;
  const BenchDefinition* findBench(const std::string& name) const;
  std::vector<std::string> sceneNames() const;
  std::vector<std::string> benchNames() const;

 private:
  std::vector<SceneDefinition> m_scenes;
  std::vector<BenchDefinition> m_benches;
  std::vector<CommandDefinition> m_commands;
};

struct SceneRegistrar {
  explicit SceneRegistrar(SceneDefinition scene) { SceneRegistry::instance().add(std::move(scene)); }
  explicit SceneRegistrar(BenchDefinition bench) { SceneRegistry::instance().add(std::move(bench)); }
  explicit SceneRegistrar(CommandDefinition command) { SceneRegistry::instance().add(std::move(command)); }
};

// Runs a scene as the CLI does (parameters already set): validates, creates outDir, writes
// scene.ini, runs. Throws ParameterError on bad input.
int runScene(const SceneDefinition& scene, Parameters& params, const RunContext& context);
// Its first part: validates, claims and creates outDir (removing an earlier run's files with
// context.overwrite), writes scene.ini. For a loop of one's own over a SteppedScene (the Python module).
void prepareRunFolder(const SceneDefinition& scene, const Parameters& params, const RunContext& context);

// The scene of that name [throws ParameterError listing the scenes].
const SceneDefinition& findSceneOrThrow(const std::string& name);
// The checks of `icebond run`'s options (--vtk-every, --threads, --checkpoint-every) [ParameterError].
void checkRunOptions(const SceneDefinition& scene, int vtkEvery, int threads, double checkpointEvery);

// `icebond resume DIR`: rebuilds the run's scene from DIR/scene.ini, loads DIR/checkpoint.bin and
// continues, appending to the outputs (truncated to the checkpoint first). The CLI and the Python
// module both run it. Returns the exit code as runSteppedScene does.
struct ResumeOptions {
  int threads = 0;                   // 0: the checkpoint's (another count is not bitwise)
  std::optional<double> duration{};  // a new total simulated time [s]; scene.ini is rewritten with it
  bool stability = false;            // report the checkpointed state's stability limit and stop
  bool quiet = false;
  std::ostream* log = nullptr;
  std::string resumeCommand = "icebond resume";  // RunContext::resumeCommand of the resumed run
};
int resumeRun(const std::filesystem::path& dir, const ResumeOptions& options);

// The command line of a program of one's own around the stepped scene registered as `sceneName`:
//   PROGRAM run DIR [key=value ...]   a run into DIR (snapshots and checkpoints as in `options`)
//   PROGRAM resume DIR [DURATION]     continues it from its checkpoint, to a new end time [s] if given
//   PROGRAM help                      the scene's keys, defaults and ranges
// An interrupted run names `PROGRAM resume DIR`. Bad input is printed after the program's name: exit 2.
struct SceneMainOptions {
  int vtkEvery = 0;              // a snapshot every N output samples (0: none)
  double checkpointEvery = 0.0;  // simulated seconds between checkpoints (0: only on SIGINT/SIGTERM)
};
int sceneMain(int argc, char** argv, const std::string& sceneName, const SceneMainOptions& options = {});

}  // namespace icebond::scenes
