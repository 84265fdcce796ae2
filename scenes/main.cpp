// icebond: the command-line front end (run a scene, run a benchmark, print versions).
#include <LinearMath/btScalar.h>

#include <boost/program_options.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

#include "scenes/scene_registry.h"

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
         "  icebond run SCENE --help          (lists the scene's parameters and defaults)\n"
         "  icebond bench NAME [--particles N] [--steps S] [--threads T]\n";
  for (const auto& c : reg.commands()) out << "  icebond " << c.name << " ...   " << c.summary << "\n";
  out << "\nscenes:\n";
  for (const auto& n : reg.sceneNames()) out << "  " << n << "  - " << reg.findScene(n)->summary << "\n";
  out << "benchmarks:\n";
  for (const auto& n : reg.benchNames()) out << "  " << n << "  - " << reg.findBench(n)->summary << "\n";
}

void setThreads(int threads) {
#ifdef ICEBOND_HAVE_OPENMP
  if (threads > 0) omp_set_num_threads(threads);
#else
  (void)threads;
#endif
}

int runCommand(const std::vector<std::string>& args) {
  po::options_description opts("run options");
  std::string out, config;
  std::vector<std::string> sets;
  int vtkEvery = 0, threads = 0;
  opts.add_options()("help,h", "show the scene's parameters")("out,o", po::value(&out), "output folder (required)")(
      "set,s", po::value(&sets)->composing(), "key=value, repeatable")("config,c", po::value(&config),
                                                                        "INI file of key = value")(
      "vtk-every", po::value(&vtkEvery)->default_value(0), "VTK particle snapshot every N output samples")(
      "threads", po::value(&threads)->default_value(0), "OpenMP threads (0: default)")("quiet,q", "no progress");
  po::options_description hidden;
  std::string sceneName;
  hidden.add_options()("scene", po::value(&sceneName));
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("scene", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
  po::notify(vm);
  if (sceneName.empty()) {
    if (vm.count("help")) {
      std::cout << opts;
      return 0;
    }
    throw icebond::ParameterError("run: no scene given (scenes: see `icebond --help`)");
  }
  const auto* scene = SceneRegistry::instance().findScene(sceneName);
  if (!scene) {
    std::string known;
    for (const auto& n : SceneRegistry::instance().sceneNames()) known += (known.empty() ? "" : ", ") + n;
    throw icebond::ParameterError("unknown scene '" + sceneName + "' (scenes: " + known + ")");
  }
  icebond::scenes::Parameters params;
  scene->declare(params);
  if (vm.count("help")) {
    std::cout << "icebond run " << scene->name << " - " << scene->summary << "\n\n" << opts << "\nparameters:\n";
    params.printHelp(std::cout);
    return 0;
  }
  if (out.empty()) throw icebond::ParameterError("run: --out DIR is required");
  if (vtkEvery < 0) throw icebond::ParameterError("parameter 'vtk-every' = " + std::to_string(vtkEvery) + " must be >= 0");
  if (threads < 0) throw icebond::ParameterError("parameter 'threads' = " + std::to_string(threads) + " must be >= 0");
  if (!config.empty()) params.loadIni(config);
  for (const auto& s : sets) params.setAssignment(s);
  setThreads(threads);
  icebond::scenes::RunContext ctx{params, out, vtkEvery, threads, vm.count("quiet") > 0, &std::cout};
  return icebond::scenes::runScene(*scene, params, ctx);
}

int benchCommand(const std::vector<std::string>& args) {
  po::options_description opts("bench options");
  icebond::scenes::BenchArgs b;
  std::string name;
  opts.add_options()("help,h", "help")("particles,n", po::value(&b.particles)->default_value(30000), "particle count")(
      "steps", po::value(&b.steps)->default_value(2000), "time steps")("threads", po::value(&b.threads)->default_value(0),
                                                                          "OpenMP threads (0: default)");
  po::options_description hidden;
  hidden.add_options()("name", po::value(&name));
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("name", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
  po::notify(vm);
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
  setThreads(b.threads);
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
    if (const auto* c = SceneRegistry::instance().findCommand(command)) return c->run(rest);
    std::cerr << "icebond: unknown command '" << command << "'\n\n";
    printUsage(std::cerr);
    return 2;
  } catch (const po::error& e) {
    std::cerr << "icebond: " << e.what() << "\n";
    return 2;
  } catch (const icebond::ParameterError& e) {
    std::cerr << "icebond: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "icebond: run stopped: " << e.what() << "\n";
    return 1;
  }
}
