#pragma once
// Reader for MoorDyn v2 input files (https://moordyn.readthedocs.io, "The v2 Input File"): the
// LINE TYPES, POINTS, LINES, FAILURE and OPTIONS sections, for a mooring of lines that each run
// from a Fixed (anchor) point to a Vessel/Coupled (fairlead) point. Anything this model cannot
// represent (free or body points, rods, bodies, bending stiffness, nonlinear tables, waves,
// currents, point masses on fairleads) and any unknown section, option or malformed entry throws
// icebond::ParameterError naming the file, the line number, the entry and the allowed values.
// OUTPUTS entries are read and ignored. tScheme takes MoorDyn's explicit one-step schemes Euler, Heun,
// RK2 and RK4 (mooring/lumped_mass_line.h) and refuses the others by name; without it IceBond's lines
// integrate with semi-implicit Euler, which is none of MoorDyn's (MoorDyn's default is RK2; the two
// agree as dt -> 0). Seabed friction read from a MoorDyn file uses MoorDyn's saturated-damping model so
// that both codes run the same physics.
#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "mooring/mooring_system.h"

namespace icebond::mooring {

// MoorDyn's initial-condition generation: relax the lines with the fairleads held, checking every dtIC
// whether every fairlead tension changed by less than threshIC (relative), for at most TmaxIC. The
// defaults are MoorDyn-C's (moordyn.readthedocs.io, "Options").
struct MoorDynInitialConditions {
  double interval = 1.0;    // dtIC [s]
  double maximumTime = 120.0;  // TmaxIC [s]
  double threshold = 0.001;  // threshIC [-]
  bool given = false;        // any of the three in the file
};

struct MoorDynInput {
  MooringSystemConfig config;               // lines (anchor world, fairlead vessel frame), environment, dtM
  std::vector<std::string> lineTypeNames;   // one per line, as in the file
  std::vector<int> lineIds;                 // the file's line IDs, in config order
  MoorDynInitialConditions initialConditions;
  // options accepted without effect on the results here, each as "name (why)"
  std::vector<std::string> ignoredOptions;
};

MoorDynInput readMoorDynFile(const std::filesystem::path& file);
MoorDynInput parseMoorDyn(std::istream& in, const std::string& sourceName);

// Writes `config` as a MoorDyn v2 input file (one line type per distinct LineProperties name,
// anchors as Fixed points, fairleads as Vessel points, failures, options), so the same mooring can
// be run in MoorDyn. Friction is written only with the MoorDyn saturated-damping model.
void writeMoorDyn(const MooringSystemConfig& config, std::ostream& out, const std::string& title);

}  // namespace icebond::mooring
