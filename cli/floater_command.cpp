// `icebond floater check FILE`: reads a floater definition, runs its consistency checks and prints its
// model (mass, displacement, added mass, mooring at rest, linear natural periods).
// `icebond floater write-arctic-spar DIR`: writes the reference Arctic Spar's definition and MoorDyn
// mooring (the shipped floaters/arctic_spar files are this command's output).
#include <iostream>

#include "common/validation.h"
#include "floater/arctic_spar.h"
#include "floater/floater.h"
#include "runtime/scene_registry.h"

namespace icebond::scenes {
namespace {

int floaterCommand(const std::vector<std::string>& args) {
  auto usage = [] {
    std::cerr << "usage: icebond floater check FILE|arctic-spar\n"
                 "       icebond floater hydro FILE|arctic-spar --out DIR\n"
                 "       icebond floater write-arctic-spar DIR\n";
    return 2;
  };
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    std::cout << "usage: icebond floater check FILE|arctic-spar\n"
                 "       icebond floater hydro FILE|arctic-spar --out DIR\n"
                 "       icebond floater write-arctic-spar DIR\n"
                 "check: reads the definition, runs its consistency checks and prints its model, static restoring\n"
                 "and linear natural periods; exit 1 when it is statically unstable in heave, roll or pitch\n"
                 "hydro: the model's added mass A(omega) and radiation damping B(omega) in every DOF pair it has,\n"
                 "written as DIR/hydrodynamics.1 (WAMIT .1, ULEN 1 m) and DIR/hydrodynamics.csv (SI)\n";
    return 0;
  }
  if (args.size() == 4 && args[0] == "hydro") {
    if (args[2] != "--out") return usage();
    const FloaterModel m = prepareFloater(readFloaterFile(resolveFloaterFile(args[1])));
    std::cout << writeFloaterHydrodynamics(m, args[3]);
    return 0;
  }
  if (args.size() != 2) return usage();
  if (args[0] == "check") {
    const FloaterModel m = prepareFloater(readFloaterFile(resolveFloaterFile(args[1])));
    std::cout << m.report();
    const auto unstable = m.staticInstabilities();
    for (const auto& u : unstable) std::cerr << "error: floater '" << m.definition.name << "' " << u << "\n";
    if (!unstable.empty()) {
      std::cout << "checks FAILED: the floater is statically unstable\n";
      return 1;
    }
    std::cout << "checks passed" << (m.warnings.empty() ? "" : " (with warnings)") << "\n";
    return 0;
  }
  if (args[0] == "write-arctic-spar") {
    writeArcticSparFloater(args[1]);
    std::cout << "wrote " << (std::filesystem::path(args[1]) / "arctic_spar.ini").string() << " and "
              << (std::filesystem::path(args[1]) / "arctic_spar_mooring.dat").string() << "\n";
    return 0;
  }
  return usage();
}

const SceneRegistrar kFloater(CommandDefinition{
    "floater", "check a floater definition file (checks, natural periods), write its A(w) and B(w), or write the Arctic Spar's",
    floaterCommand});

}  // namespace
}  // namespace icebond::scenes
