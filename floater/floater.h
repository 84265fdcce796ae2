#pragma once
// A floater is data (DESIGN.md section 7): one INI definition file describes a floating platform
// completely, and free-decay, spar-ice and the paper workflow build it through one code path
// (docs/floaters.md describes every key):
//   [floater]        name
//   [environment]    water-density, gravity, water-depth
//   [mass]           mass, centre-of-gravity (x y z), inertia about the CG (Ixx Iyy Izz [Ixy Ixz Iyz])
//   [geometry]       profile = z r, z r, ... (a body of revolution, keel to top, hull frame), or
//                    mesh = FILE (.obj or .stl: a closed, convex triangle mesh; with WAMIT only)
//   [hydrodynamics]  model = strip-theory | wamit | bem; wamit = ROOT (ROOT.1, ROOT.hst), wamit-ulen,
//                    displaced-volume (ROOT.3 is read and checked when it exists); added-mass-coefficient, keel-added-mass-coefficient;
//                    panel-size, waterline-panel-size, frequency-min, frequency-max, frequency-count,
//                    irregular-frequencies = remove | keep (bem: A(w), B(w),
//                    A(0), A_inf computed at set-up from the wetted profile, hydro/axisymmetric_radiation.h);
//                    drag-coefficient, keel-drag-coefficient (Morison)
//   [mooring]        model = none | stiffness | moordyn; moordyn = FILE; stiffness = 36 values
//                    (row-major, about the reference point); vertical-load, vertical-load-z
//   [damping]        linear = 36 values, quadratic = 36 values (F_i = -B_ij v_j - Q_ij |v_j| v_j)
//   [checks]         buoyancy = error | warning, buoyancy-tolerance; displacement = error |
//                    warning, displacement-tolerance
//   [reference]      natural-periods = 6 values [s] (0: not given), source = text: published
//                    periods that free-decay reports its own beside
// Paths are relative to the file. The hull frame has its origin at the reference point on the axis
// at still water, z up. Before the first step the model checks that weight plus the mooring's
// vertical load balances buoyancy (within buoyancy-tolerance of the weight) and that the WAMIT
// restoring and displacement agree with the profile (within displacement-tolerance).
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bullet_ext/hull_body.h"
#include "hydro/added_mass.h"
#include "hydro/axisymmetric_radiation.h"
#include "hydro/hull_dynamics.h"
#include "hydro/hull_profile.h"
#include "hydro/hydrostatics.h"
#include "hydro/radiation_memory.h"
#include "hydro/triangle_mesh.h"
#include "hydro/wamit_reader.h"
#include "mooring/moordyn_reader.h"

namespace icebond::scenes {

enum class FloaterHydrodynamics { StripTheory, Wamit, Bem };
enum class FloaterMooring { None, Stiffness, MoorDyn };
enum class CheckAction { Error, Warning };

struct FloaterDefinition {
  std::filesystem::path file;  // the definition file (empty: made in code)
  std::string name = "floater";
  hydro::WaterProperties water;
  double waterDepth = 320.0;  // [m]
  hydro::HullMassProperties mass;
  hydro::HullProfile profile;      // a body of revolution (empty with a mesh)
  std::filesystem::path meshFile;  // or a triangle mesh (absolute once read)
  hydro::TriangleMesh mesh;
  bool hasMesh() const { return !meshFile.empty(); }
  FloaterHydrodynamics hydrodynamics = FloaterHydrodynamics::StripTheory;
  hydro::StripTheoryOptions stripTheory;
  std::filesystem::path wamitRoot;   // ROOT of ROOT.1 and ROOT.hst (absolute once read)
  double wamitLength = 1.0;          // ULEN [m]
  double wamitDisplacedVolume = 0.0;  // V0 of the WAMIT run [m^3] (0: not given)
  // model = bem: the axisymmetric radiation BEM on the wetted profile (water depth: waterDepth)
  double bemPanelSize = 2.0;           // largest panel length [m]
  double bemWaterlinePanelSize = 0.0;  // panel length at the waterline and corners [m] (0: bemPanelSize / 4)
  double bemFrequencyMin = 0.02;       // first frequency of the table [rad/s]
  double bemFrequencyMax = 0.0;        // last [rad/s] (0: bemDefaultFrequencyMax)
  int bemFrequencyCount = 50;          // frequencies, evenly spaced from min to max [-]
  // the lid on the interior free surface that removes the irregular frequencies (irregular-frequencies = remove);
  // false (keep): the body alone, frequency-max below the first irregular frequency
  bool bemRemoveIrregularFrequencies = true;
  double dragCoefficient = 1.0;      // Morison Cd of the hull strips [-]
  double keelDragCoefficient = 0.0;  // axial Cd of the keel disc [-]
  FloaterMooring mooring = FloaterMooring::None;
  std::filesystem::path moordynFile;  // absolute once read
  hydro::Matrix6d mooringStiffness = hydro::Matrix6d::Zero();  // about the reference point [N/m, N, N m/rad]
  double mooringVerticalLoad = 0.0;                            // downward pull at rest [N]
  double mooringVerticalLoadZ = 0.0;  // hull-frame height where it acts (on the axis) [m]
  hydro::Matrix6d linearDamping = hydro::Matrix6d::Zero();     // [N s/m ... N m s/rad]
  hydro::Matrix6d quadraticDamping = hydro::Matrix6d::Zero();  // [N s^2/m^2 ...]
  CheckAction buoyancyCheck = CheckAction::Error;
  double buoyancyTolerance = 0.01;  // of the weight [-]
  CheckAction displacementCheck = CheckAction::Error;
  double displacementTolerance = 0.02;  // relative [-]
  std::array<double, 6> referencePeriods{};  // published natural periods [s] (0: none)
  std::string referenceSource;               // where they come from

  // Throws ParameterError naming the file, the section.key, its value and the allowed range.
  void validate() const;
  void checkMesh(const std::string& at) const;  // closed, oriented, convex; WAMIT; no Morison drag
};

// Reads and validates a definition; every error names the file, the line and the key.
FloaterDefinition readFloaterFile(const std::filesystem::path& file);
// Writes it with every number to 17 significant digits (read back bit for bit); paths relative to
// the file's folder.
void writeFloaterFile(const FloaterDefinition& definition, const std::filesystem::path& file,
                      const std::string& headerComment);

// What a scene builds from a definition, its checks passed.
struct FloaterModel {
  FloaterDefinition definition;
  hydro::UprightDisplacement displacement;  // of the profile or the mesh, at rest (a mesh's waterline
                                            // radius: that of the circle of its waterplane area)
  hydro::Matrix6d addedMassInfinite = hydro::Matrix6d::Zero();
  hydro::Matrix6d hydrostaticStiffness = hydro::Matrix6d::Zero();  // buoyancy only (no weight)
  std::optional<hydro::WamitRadiation> wamit;  // read (wamit) or computed (bem): A(w), B(w), A(0), A_inf
  // bem only: what the solver did
  std::size_t bemPanels = 0, bemLidPanels = 0;  // on the body, on the interior free surface (the lid)
  double bemIrregularFrequency = 0.0;  // the solver's estimate of the first irregular frequency [rad/s]
  double bemSeconds = 0.0;             // wall time of the set-up and the solve [s]
  std::optional<hydro::WamitExcitation> excitation;  // ROOT.3 when it exists (read and checked; no waves yet)
  std::optional<mooring::MoorDynInput> moordyn;
  double mooringVerticalLoad = 0.0;                                // at rest, downward [N]
  hydro::Matrix6d mooringStiffness = hydro::Matrix6d::Zero();      // at rest
  std::vector<std::string> warnings;                               // checks turned into warnings
  // Linear natural periods of the coupled 6-DOF system (M_rb + A, C + C_weight + K_mooring), one per
  // DOF (the mode with the DOF's largest share of potential energy; A(w) at the mode's own
  // frequency with WAMIT, A_inf with strip theory) [s]
  std::array<double, 6> naturalPeriods{};
  // Linear periods of each DOF alone, every other DOF locked: 2 pi sqrt((M_ii + A_ii(w)) / K_ii) [s]
  // (free-decay with free-dofs = single; inf where K_ii <= 0)
  std::array<double, 6> singleDofPeriods{};
  // The static restoring of each DOF at rest: C_ii + K_ii of the mooring, with the weight's -m g z_G in roll
  // and pitch [N/m, N m/rad]; heave, roll and pitch must be positive for the floater to float upright.
  std::array<double, 6> staticRestoring() const;
  // "pitch: C55 + K55 - m g z_G = ... N m/rad (GM ... m)" for each of heave, roll, pitch that is not positive
  std::vector<std::string> staticInstabilities() const;
  // Throws a ParameterError naming the unstable DOFs when there are any (`use` says what needs stability).
  void requireStaticStability(const std::string& use) const;
  std::string report() const;
};
// Reads the WAMIT and MoorDyn files (or computes the BEM coefficients), runs the checks (ParameterError when
// one fails and is an error).
FloaterModel prepareFloater(const FloaterDefinition& definition);
// The model's hydrodynamic coefficients in every DOF pair that is nonzero anywhere: DIR/hydrodynamics.1
// (WAMIT .1: PER = -1 A(0), PER = 0 A(inf), then each frequency, Abar = A / (rho L^k), Bbar = B / (rho
// omega L^k), L = 1 m) and DIR/hydrodynamics.csv (omega_rad_s, period_s, then A_ij and B_ij in SI). Strip
// theory has A(inf) only (no frequency dependence, no radiation damping). Returns the files' text summary:
// the diagonal A_ii(inf) of every DOF and A_ii, B_ii at a few frequencies.
std::string writeFloaterHydrodynamics(const FloaterModel& model, const std::filesystem::path& dir);
// The radiation BEM's options of a definition: its water, depth, panel sizes and the lid (hydrodynamics.model = bem).
hydro::AxisymmetricRadiationOptions bemOptions(const FloaterDefinition& definition);
// The highest frequency whose deep-water wavelength 2 pi g / omega^2 spans `panels` waterline panels [rad/s]: with
// the lid, frequency-max may go up to 5 panels per wavelength (the results there are within about 2 % of a mesh of
// half the size, docs/floaters.md), and 0 takes 8. Without the lid, 0 takes 0.9 x the first irregular frequency.
double bemResolvedFrequency(const FloaterDefinition& definition, double panels);

struct FloaterLoadOptions {
  bool nonlinearHydrostatics = false;  // exact submerged volume instead of the linear matrix
  mooring::MooringModel mooringModel = mooring::MooringModel::QuasiStaticCatenary;  // a MoorDyn mooring
  double mooringSettle = 60.0;              // lumped-mass lines relax this long at the start pose [s]
  double radiationSampleInterval = hydro::kDefaultRadiationSampleInterval;  // radiation memory kernel [s]
  double radiationMemory = hydro::kDefaultRadiationMemory;                  // [s]
};
btx::HullBodyDef floaterHullDef(const FloaterModel& model, const ice::Material* iceMaterial);
// Hydrostatics, Morison drag, radiation memory (WAMIT or BEM), the mooring and the extra damping.
void addFloaterLoads(btx::HullBody& hull, const FloaterModel& model, const FloaterLoadOptions& options);

// The shipped definition of the reference Arctic Spar (floaters/arctic_spar/arctic_spar.ini).
std::filesystem::path shippedFloaterDirectory();
std::filesystem::path arcticSparFloaterFile();
// "arctic-spar" -> the shipped file; anything else is a path.
std::filesystem::path resolveFloaterFile(const std::string& value);

}  // namespace icebond::scenes
