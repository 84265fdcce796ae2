// icebond: the command-line front end (run a scene, run a benchmark, print versions).
#include <LinearMath/btScalar.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <functional>
#include <exception>
#include <fstream>
#include <map>
#include <iostream>
#include <string>
#include <vector>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include "common/decimal.h"
#include "runtime/checkpoint.h"
#include "runtime/scene_common.h"
#include "runtime/scene_registry.h"
#include "runtime/stepped_scene.h"

namespace po = boost::program_options;
using icebond::scenes::SceneRegistry;

static_assert(sizeof(btScalar) == 8, "IceBond needs Bullet in double precision");

namespace {

void printUsage(std::ostream& out) {
  const auto& reg = SceneRegistry::instance();
  out << "IceBond " ICEBOND_VERSION " - bonded-particle level ice against moored floating platforms\n\n"
         "usage:\n"
         "  icebond --version\n"
         "  icebond run SCENE --out DIR [--set key=value]... [--config FILE] [--vtk-every N] [--threads T]\n"
         "                    [--checkpoint-every SECONDS] [--overwrite]\n"
         "  icebond resume DIR [--threads T] [--duration S]   (continues a checkpointed or interrupted run)\n"
         "  icebond run SCENE --help          (lists the scene's parameters and defaults)\n"
         "  icebond bench NAME [--particles N] [--steps S] [--threads T]\n";
  for (const auto& c : reg.commands()) out << "  icebond " << c.name << " ...   " << c.summary << "\n";
  out << "\nscenes:\n";
  for (const auto& n : reg.sceneNames()) out << "  " << n << "  - " << reg.findScene(n)->summary << "\n";
  out << "benchmarks:\n";
  for (const auto& n : reg.benchNames()) out << "  " << n << "  - " << reg.findBench(n)->summary << "\n";
}

// Parses `args` with `opts` and one positional argument `name` stored in `value`.
po::variables_map parseWithPositional(const std::vector<std::string>& args, const po::options_description& opts,
                                      const char* name, std::string& value) {
  po::options_description hidden;
  hidden.add_options()(name, po::value(&value));
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add(name, 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
  po::notify(vm);
  return vm;
}

int runCommand(const std::vector<std::string>& args) {
  po::options_description opts("run options");
  std::string out, config;
  std::vector<std::string> sets;
  int vtkEvery = 0, threads = 0;
  double checkpointEvery = 0.0;
  opts.add_options()("help,h", "show the scene's parameters")("out,o", po::value(&out), "output folder (required)")(
      "set,s", po::value(&sets)->multitoken()->composing(), "key=value [key=value ...], repeatable")("config,c", po::value(&config),
                                                                        "INI file of key = value")(
      "vtk-every", po::value(&vtkEvery)->default_value(0), "VTK particle snapshot every N output samples")(
      "threads", po::value(&threads)->default_value(0), "OpenMP threads (0: default)")(
      "checkpoint-every", po::value(&checkpointEvery)->default_value(0.0),
      "write DIR/checkpoint.bin every SECONDS of simulated time (0: only on SIGINT/SIGTERM)")(
      "overwrite", "replace a run already in --out DIR (else such a folder is refused)")("quiet,q", "no progress");
  std::string sceneName;
  const po::variables_map vm = parseWithPositional(args, opts, "scene", sceneName);
  if (sceneName.empty()) {
    if (vm.count("help")) {
      std::cout << opts;
      return 0;
    }
    throw icebond::ParameterError("run: no scene given (scenes: see `icebond --help`)");
  }
  const auto* scene = &icebond::scenes::findSceneOrThrow(sceneName);
  icebond::scenes::Parameters params;
  scene->declare(params);
  if (vm.count("help")) {
    std::cout << "icebond run " << scene->name << " - " << scene->summary << "\n\n" << opts << "\nparameters:\n";
    params.printHelp(std::cout);
    return 0;
  }
  if (out.empty()) throw icebond::ParameterError("run: --out DIR is required");
  icebond::scenes::checkRunOptions(*scene, vtkEvery, threads, checkpointEvery);
  if (!config.empty()) params.loadIni(config);
  {
    std::map<std::string, std::string> given;  // --set twice for one key is a mistake, not an override
    for (const auto& s : sets) {
      const std::string key = icebond::trimmed(s.substr(0, s.find('=')));
      if (const auto it = given.find(key); it != given.end() && s.find('=') != std::string::npos)
        throw icebond::ParameterError("parameter '" + key + "' is set twice: --set " + it->second + " and --set " + s);
      given[key] = s;
      params.setAssignment(s);
    }
  }
  icebond::scenes::setThreadCount(threads);
  icebond::scenes::requireThreadsCanStart(threads);
  icebond::scenes::RunContext ctx{params, out, vtkEvery, threads, vm.count("quiet") > 0, &std::cout, 0.0, ""};
  ctx.checkpointEvery = checkpointEvery;
  ctx.overwrite = vm.count("overwrite") > 0;
  return icebond::scenes::runScene(*scene, params, ctx);
}

// `icebond resume DIR`: rebuilds the run's scene from DIR/scene.ini, loads DIR/checkpoint.bin and
// continues, appending to the outputs (truncated to the checkpoint first).
int resumeCommand(const std::vector<std::string>& args) {
  po::options_description opts("resume options");
  std::string dir;
  int threads = 0;
  double duration = 0.0;
  opts.add_options()("help,h", "help")("threads", po::value(&threads)->default_value(0),
                                       "OpenMP threads (0: the checkpoint's; another count is not bitwise)")(
      "duration", po::value(&duration)->default_value(0.0), "new total simulated time [s] (0: the run's)")(
      "stability", "report the checkpointed state's time-step stability limit (bonds, and bonds with the contacts "
                   "touching then) and stop; nothing is written")(
      "quiet,q", "no progress");
  const po::variables_map vm = parseWithPositional(args, opts, "dir", dir);
  if (vm.count("help")) {
    std::cout << "icebond resume DIR [--threads T] [--duration S] [--stability]\n" << opts;
    return 0;
  }
  if (dir.empty()) throw icebond::ParameterError("resume: give the run directory (icebond resume DIR)");
  icebond::scenes::ResumeOptions options;
  options.threads = threads;
  if (!vm["duration"].defaulted()) options.duration = duration;
  options.stability = vm.count("stability") > 0;
  options.quiet = vm.count("quiet") > 0;
  options.log = &std::cout;
  return icebond::scenes::resumeRun(dir, options);
}

int benchCommand(const std::vector<std::string>& args) {
  po::options_description opts("bench options");
  icebond::scenes::BenchArgs b;
  std::string name;
  opts.add_options()("help,h", "help")("particles,n", po::value(&b.particles)->default_value(30000), "particle count")(
      "steps", po::value(&b.steps)->default_value(2000), "time steps")("threads", po::value(&b.threads)->default_value(0),
                                                                          "OpenMP threads (0: default)");
  const po::variables_map vm = parseWithPositional(args, opts, "name", name);
  if (vm.count("help")) {
    std::cout << "icebond bench NAME\n" << opts;
    return 0;
  }
  const auto* bench = SceneRegistry::instance().findBench(name);
  if (!bench) {
    std::string known;
    for (const auto& n : SceneRegistry::instance().benchNames()) known += (known.empty() ? "" : ", ") + n;
    throw icebond::ParameterError("unknown benchmark '" + name + "' (benchmarks: " + known + ")");
  }
  if (b.particles <= 0) throw icebond::ParameterError("parameter 'particles' = " + std::to_string(b.particles) + " must be > 0");
  if (b.steps <= 0) throw icebond::ParameterError("parameter 'steps' = " + std::to_string(b.steps) + " must be > 0");
  if (b.threads < 0) throw icebond::ParameterError("parameter 'threads' = " + std::to_string(b.threads) + " must be >= 0");
  icebond::scenes::setThreadCount(b.threads);
  icebond::scenes::requireThreadsCanStart(b.threads);
  b.log = &std::cout;
  return bench->run(b);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      printUsage(std::cout);
      return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version" || args[0] == "version") {
      const int v = btGetVersion();
      std::cout << "IceBond " ICEBOND_VERSION "\nBullet " << v / 100 << "." << v % 100 << " ("
                << (sizeof(btScalar) == 8 ? "double" : "single") << " precision, btScalar = " << sizeof(btScalar) * 8
                << " bit)\n";
#ifdef ICEBOND_HAVE_OPENMP
      std::cout << "OpenMP " << _OPENMP << ", " << omp_get_max_threads() << " threads\n";
#endif
      return 0;
    }
    const std::string command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "run") return runCommand(rest);
    if (command == "bench") return benchCommand(rest);
    if (command == "resume") return resumeCommand(rest);
    if (const auto* c = SceneRegistry::instance().findCommand(command)) return c->run(rest);
    std::cerr << "icebond: unknown command '" << command << "'\n\n";
    printUsage(std::cerr);
    return 2;
  } catch (const po::error& e) {
    std::cerr << "icebond: " << e.what() << "\n";
    return 2;
  } catch (const icebond::CheckpointError& e) {
    std::cerr << "icebond: checkpoint error: " << e.what() << "\n";
    return 3;
  } catch (const icebond::ParameterError& e) {
    std::cerr << "icebond: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "icebond: run stopped: " << e.what() << "\n";
    return 1;
  }
}
