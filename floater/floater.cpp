#include "floater/floater.h"

#include <iomanip>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/decimal.h"
#include "hydro/axisymmetric_radiation.h"
#include "hydro/dof_names.h"
#include "hydro/morison_drag.h"
#include "hydro/radiation_memory.h"
#include "hydro/simple_loads.h"
#include "common/validation.h"
#include "mooring/mooring_system.h"
#include "runtime/ini_file.h"

#ifndef ICEBOND_FLOATER_DIR
#define ICEBOND_FLOATER_DIR "floaters"
#endif

namespace icebond::scenes {
namespace fs = std::filesystem;

namespace {

constexpr const auto& kDof = hydro::kDofNames;

std::string num(double v) { return formatShortest(v); }
std::string num4(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string matrixText(const hydro::Matrix6d& m) {
  bool diagonal = true;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (i != j && m(i, j) != 0.0) diagonal = false;
  // appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "literal" + string here
  std::string s;
  if (diagonal) {
    for (int i = 0; i < 6; ++i) {
      if (i) s += ' ';
      s += num(m(i, i));
    }
    return s;
  }
  for (int i = 0; i < 6; ++i) {
    if (i) s += ",\n   ";
    for (int j = 0; j < 6; ++j) {
      if (j) s += ' ';
      s += num(m(i, j));
    }
  }
  return s;
}

// A(w) of the WAMIT table at w, linear between the tabulated frequencies; A(0) or the first row
// below them, A_inf above.
hydro::Matrix6d addedMassAt(const hydro::WamitRadiation& w, double omega) {
  const auto& f = w.frequencies;
  if (f.empty()) return w.addedMassInfinite;
  if (omega <= f.front()) {
    if (!w.hasZero || f.front() <= 0) return w.addedMass.front();
    const double s = omega / f.front();
    return (1 - s) * w.addedMassZero + s * w.addedMass.front();
  }
  if (omega >= f.back()) return w.addedMass.back();
  std::size_t k = 1;
  while (f[k] < omega) ++k;
  const double s = (omega - f[k - 1]) / (f[k] - f[k - 1]);
  return (1 - s) * w.addedMass[k - 1] + s * w.addedMass[k];
}

// Per DOF: the period of the mode in which that DOF has its largest share of potential energy.
std::array<double, 6> coupledPeriods(const hydro::Matrix6d& rigid, const hydro::Matrix6d& stiffness,
                                     const hydro::WamitRadiation* wamit, const hydro::Matrix6d& addedMass) {
  std::array<double, 6> periods{};
  auto solve = [&](const hydro::Matrix6d& a) {
    const hydro::Matrix6d m = 0.5 * ((rigid + a) + (rigid + a).transpose());
    const hydro::Matrix6d k = 0.5 * (stiffness + stiffness.transpose());
    return Eigen::GeneralizedEigenSolver<hydro::Matrix6d>(k, m);
  };
  auto share = [&](const Eigen::Matrix<double, 6, 1>& phi, int dof) {
    const hydro::Matrix6d k = 0.5 * (stiffness + stiffness.transpose());
    const double total = phi.dot(k * phi);
    return total > 0 ? std::abs(phi(dof) * (k * phi)(dof)) / total : 0.0;
  };
  // modes to DOFs: repeatedly the largest remaining share, so that each DOF gets its own mode (surge
  // and sway, roll and pitch are degenerate pairs whose eigenvectors may come out mixed)
  auto assign = [&](const hydro::Matrix6d& a, std::array<double, 6>& omega) {
    const auto es = solve(a);
    double sh[6][6];
    bool usable[6];
    for (int m = 0; m < 6; ++m) {
      const double lambda = es.eigenvalues()(m).real();
      usable[m] = lambda > 0 && std::abs(es.eigenvalues()(m).imag()) <= 1e-9 * std::abs(lambda);
      const Eigen::Matrix<double, 6, 1> phi = es.eigenvectors().col(m).real();
      for (int dof = 0; dof < 6; ++dof) sh[dof][m] = usable[m] ? share(phi, dof) : -1.0;
    }
    bool dofDone[6] = {}, modeDone[6] = {};
    omega.fill(0.0);
    for (int round = 0; round < 6; ++round) {
      int bd = -1, bm = -1;
      for (int dof = 0; dof < 6; ++dof)
        for (int m = 0; m < 6; ++m)
          if (!dofDone[dof] && !modeDone[m] && usable[m] && (bd < 0 || sh[dof][m] > sh[bd][bm])) bd = dof, bm = m;
      if (bd < 0) break;
      dofDone[bd] = modeDone[bm] = true;
      omega[bd] = std::sqrt(es.eigenvalues()(bm).real());
    }
  };
  for (int dof = 0; dof < 6; ++dof) {
    // with WAMIT, A(w) at the DOF's own mode frequency, found by fixed-point iteration
    hydro::Matrix6d a = addedMass;
    std::array<double, 6> omega{};
    double w = 0.0;
    for (int it = 0; it < (wamit ? 60 : 1); ++it) {
      assign(a, omega);
      const bool done = omega[dof] > 0 && std::abs(omega[dof] - w) < 1e-10 * omega[dof];
      w = omega[dof];
      if (!wamit || !(w > 0) || done) break;
      a = addedMassAt(*wamit, w);
    }
    periods[dof] = w > 0 ? 2 * M_PI / w : INFINITY;
  }
  return periods;
}

// Per DOF with every other DOF locked: 2 pi sqrt((M_ii + A_ii(w)) / K_ii), A(w) at the DOF's own
// frequency with WAMIT (fixed point), A_inf otherwise.
std::array<double, 6> singleDofPeriods(const hydro::Matrix6d& rigid, const hydro::Matrix6d& stiffness,
                                       const hydro::WamitRadiation* wamit, const hydro::Matrix6d& addedMass) {
  std::array<double, 6> periods{};
  for (int dof = 0; dof < 6; ++dof) {
    if (!(stiffness(dof, dof) > 0)) {
      periods[dof] = INFINITY;
      continue;
    }
    double a = addedMass(dof, dof), w = 0.0;
    for (int it = 0; it < (wamit ? 60 : 1); ++it) {
      const double next = std::sqrt(stiffness(dof, dof) / (rigid(dof, dof) + a));
      const bool done = std::abs(next - w) < 1e-10 * next;
      w = next;
      if (!wamit || done) break;
      a = addedMassAt(*wamit, w)(dof, dof);
    }
    periods[dof] = 2 * M_PI / w;
  }
  return periods;
}

void check(FloaterModel& m, CheckAction action, const std::string& what) {
  if (action == CheckAction::Error)
    throw ParameterError("floater '" + m.definition.name + "' (" + m.definition.file.string() + "): " + what);
  m.warnings.push_back(what);
}

}  // namespace

void FloaterDefinition::checkMesh(const std::string& at) const {
  hydro::checkClosedMesh(mesh, at + "'geometry.mesh' = " + meshFile.string());
  if (!hydro::isConvexMesh(mesh, 1e-6 * (1.0 + mesh.vertices.front().norm())))
    throw ParameterError(at + "'geometry.mesh' = " + meshFile.string() + " is not convex; ice contact uses its "
                         "convex hull, which would differ from the hull: use a convex mesh or a (z, r) profile");
  if (hydrodynamics != FloaterHydrodynamics::Wamit)
    throw ParameterError(at + "'geometry.mesh' needs 'hydrodynamics.model' = wamit (strip theory and bem need a profile)");
  if (dragCoefficient > 0 || keelDragCoefficient > 0)
    throw ParameterError(at + "'hydrodynamics.drag-coefficient' and 'keel-drag-coefficient' must be 0 with a mesh "
                         "(Morison drag acts on a profile's strips); use 'damping.quadratic'");
}

void FloaterDefinition::validate() const {
  const std::string at = "floater '" + name + "' (" + file.string() + "): ";
  auto range = [&](const std::string& key, double v, double lo, bool loIn, double hi, bool hiIn) {
    try {
      requireRange(key, v, lo, loIn, hi, hiIn);
    } catch (const ParameterError& e) {
      throw ParameterError(at + e.what());
    }
  };
  range("environment.water-density", water.density, 1.0, true, 2000.0, true);
  range("environment.gravity", water.gravity, 0.1, true, 100.0, true);
  range("environment.water-depth", waterDepth, 1.0, true, 1e5, true);
  range("mass.mass", mass.mass, 0.0, false, 1e12, true);
  for (int i = 0; i < 3; ++i) range("mass.inertia (principal)", mass.inertiaAboutCentreOfGravity(i, i), 0.0, false, 1e20, true);
  range("hydrodynamics.wamit-ulen", wamitLength, 0.0, false, 1e4, true);
  range("hydrodynamics.displaced-volume", wamitDisplacedVolume, 0.0, true, 1e9, true);
  range("hydrodynamics.drag-coefficient", dragCoefficient, 0.0, true, 10.0, true);
  range("hydrodynamics.keel-drag-coefficient", keelDragCoefficient, 0.0, true, 20.0, true);
  range("hydrodynamics.added-mass-coefficient", stripTheory.transverseCoefficient, 0.0, true, 10.0, true);
  range("hydrodynamics.keel-added-mass-coefficient", stripTheory.keelDiscCoefficient, 0.0, true, 10.0, true);
  range("mooring.vertical-load", mooringVerticalLoad, 0.0, true, 1e12, true);
  if (hydrodynamics == FloaterHydrodynamics::Bem) {
    range("hydrodynamics.panel-size", bemPanelSize, 0.0, false, 50.0, true);
    range("hydrodynamics.waterline-panel-size", bemWaterlinePanelSize, 0.0, true, bemPanelSize, true);
    range("hydrodynamics.frequency-min", bemFrequencyMin, 0.0, false, 100.0, true);
    if (bemFrequencyMax != 0.0) range("hydrodynamics.frequency-max", bemFrequencyMax, bemFrequencyMin, false, 100.0, true);
    if (bemRemoveIrregularFrequencies && bemFrequencyMax > bemResolvedFrequency(*this, 5.0))
      throw ParameterError(at + "'hydrodynamics.frequency-max' = " + num(bemFrequencyMax) +
                           " rad/s is out of range: allowed (" + num(bemFrequencyMin) + ", " +
                           num4(bemResolvedFrequency(*this, 5.0)) +
                           "] rad/s, where the deep-water wavelength spans at least 5 waterline panels (" +
                           "'hydrodynamics.waterline-panel-size'; docs/floaters.md); use smaller panels for more");
    range("hydrodynamics.frequency-count", bemFrequencyCount, 2.0, true, 2000.0, true);
  }
  range("checks.buoyancy-tolerance", buoyancyTolerance, 0.0, false, 1.0, true);
  range("checks.displacement-tolerance", displacementTolerance, 0.0, false, 1.0, true);
  if (hasMesh()) {
    checkMesh(at);
  } else if (profile.stations().size() < 2) {
    throw ParameterError(at + "'geometry.profile' needs at least two (z, r) stations");
  }
  if (!hasMesh() && !(profile.bottom() < 0.0 && profile.top() > 0.0))
    throw ParameterError(at + "'geometry.profile' must pierce the still water (keel z < 0 < top z), has z from " +
                         num(profile.bottom()) + " to " + num(profile.top()) + " m");
  const Eigen::Matrix3d& i = mass.inertiaAboutCentreOfGravity;
  if ((i - i.transpose()).norm() > 1e-12 * i.norm())
    throw ParameterError(at + "'mass.inertia' is not symmetric");
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues().minCoeff() <= 0.0)
    throw ParameterError(at + "'mass.inertia' is not positive definite");
  if (hydrodynamics == FloaterHydrodynamics::Wamit && wamitRoot.empty())
    throw ParameterError(at + "'hydrodynamics.model' = wamit needs 'hydrodynamics.wamit' = ROOT (ROOT.1, ROOT.hst)");
  if (mooring == FloaterMooring::MoorDyn && moordynFile.empty())
    throw ParameterError(at + "'mooring.model' = moordyn needs 'mooring.moordyn' = FILE");
}

FloaterDefinition readFloaterFile(const fs::path& fileIn) {
  const fs::path file = fs::weakly_canonical(fs::absolute(fileIn));
  if (fs::is_directory(file)) throw ParameterError("floater: '" + file.string() + "' is a directory, not a definition file");
  IniFile ini(file, "floater");
  FloaterDefinition d;
  d.file = file;
  d.name = ini.text("floater.name", file.stem().string());
  d.water.density = ini.number("environment.water-density", d.water.density);
  d.water.gravity = ini.number("environment.gravity", d.water.gravity);
  d.waterDepth = ini.number("environment.water-depth", d.waterDepth);
  if (!ini.has("mass.mass")) ini.fail("mass.mass", "is required (kg)");
  d.mass.mass = ini.number("mass.mass", 0.0);
  const std::vector<double> cg = ini.numbers("mass.centre-of-gravity");
  if (cg.size() != 3) ini.fail("mass.centre-of-gravity", "needs three numbers x y z (m), has " + std::to_string(cg.size()));
  d.mass.centreOfGravity = {cg[0], cg[1], cg[2]};
  const std::vector<double> in = ini.numbers("mass.inertia");
  if (in.size() != 3 && in.size() != 6)
    ini.fail("mass.inertia", "needs Ixx Iyy Izz [Ixy Ixz Iyz] about the CG (kg m^2), has " + std::to_string(in.size()) + " numbers");
  Eigen::Matrix3d inertia = Eigen::Vector3d(in[0], in[1], in[2]).asDiagonal();
  if (in.size() == 6) {
    inertia(0, 1) = inertia(1, 0) = in[3];
    inertia(0, 2) = inertia(2, 0) = in[4];
    inertia(1, 2) = inertia(2, 1) = in[5];
  }
  d.mass.inertiaAboutCentreOfGravity = inertia;
  if (ini.has("geometry.mesh") == ini.has("geometry.profile"))
    ini.fail("geometry.profile", "or 'geometry.mesh': give exactly one of them");
  if (ini.has("geometry.mesh")) {
    d.meshFile = ini.path("geometry.mesh");
    d.mesh = hydro::readTriangleMesh(d.meshFile);
  } else {
    const std::vector<double> prof = ini.numbers("geometry.profile");
    if (prof.size() < 4 || prof.size() % 2)
      ini.fail("geometry.profile", "needs pairs 'z r, z r, ...' (at least two), has " + std::to_string(prof.size()) + " numbers");
    std::vector<hydro::ProfileStation> st;
    for (std::size_t k = 0; k < prof.size(); k += 2) st.push_back({prof[k], prof[k + 1]});
    try {
      d.profile = hydro::HullProfile(st);
    } catch (const ParameterError& e) {
      ini.fail("geometry.profile", e.what());
    }
  }
  const std::string hydroModel = ini.choice("hydrodynamics.model", "strip-theory", {"strip-theory", "wamit", "bem"});
  d.hydrodynamics = hydroModel == "wamit" ? FloaterHydrodynamics::Wamit
                    : hydroModel == "bem" ? FloaterHydrodynamics::Bem
                                          : FloaterHydrodynamics::StripTheory;
  // each model's own keys: one of another model would be ignored silently, so it is refused by name
  const struct {
    FloaterHydrodynamics model;
    const char* name;
    std::vector<const char*> keys;
  } ownKeys[] = {
      {FloaterHydrodynamics::Bem, "bem",
       {"hydrodynamics.panel-size", "hydrodynamics.waterline-panel-size", "hydrodynamics.frequency-min",
        "hydrodynamics.frequency-max", "hydrodynamics.frequency-count", "hydrodynamics.irregular-frequencies"}},
      {FloaterHydrodynamics::Wamit, "wamit",
       {"hydrodynamics.wamit", "hydrodynamics.wamit-ulen", "hydrodynamics.displaced-volume"}},
      {FloaterHydrodynamics::StripTheory, "strip-theory",
       {"hydrodynamics.added-mass-coefficient", "hydrodynamics.keel-added-mass-coefficient"}},
  };
  for (const auto& own : ownKeys)
    for (const char* key : own.keys)
      if (d.hydrodynamics != own.model && ini.has(key))
        ini.fail(key, std::string("belongs to 'hydrodynamics.model' = ") + own.name + ", but the model is " + hydroModel);
  if (d.hydrodynamics == FloaterHydrodynamics::Bem && ini.has("geometry.mesh"))
    ini.fail("hydrodynamics.model", "= bem needs 'geometry.profile' (a body of revolution), not a mesh");
  d.bemPanelSize = ini.number("hydrodynamics.panel-size", d.bemPanelSize);
  d.bemWaterlinePanelSize = ini.number("hydrodynamics.waterline-panel-size", d.bemWaterlinePanelSize);
  d.bemFrequencyMin = ini.number("hydrodynamics.frequency-min", d.bemFrequencyMin);
  d.bemFrequencyMax = ini.number("hydrodynamics.frequency-max", d.bemFrequencyMax);
  d.bemRemoveIrregularFrequencies =
      ini.choice("hydrodynamics.irregular-frequencies", "remove", {"remove", "keep"}) == "remove";
  {
    const double count = ini.number("hydrodynamics.frequency-count", d.bemFrequencyCount);
    if (count != std::floor(count) || count < 2 || count > 2000)
      ini.fail("hydrodynamics.frequency-count", "= " + num(count) + " must be a whole number in [2, 2000]");
    d.bemFrequencyCount = int(count);
  }
  d.wamitRoot = ini.path("hydrodynamics.wamit");
  d.wamitLength = ini.number("hydrodynamics.wamit-ulen", d.wamitLength);
  d.wamitDisplacedVolume = ini.number("hydrodynamics.displaced-volume", 0.0);
  d.stripTheory.transverseCoefficient = ini.number("hydrodynamics.added-mass-coefficient", d.stripTheory.transverseCoefficient);
  d.stripTheory.keelDiscCoefficient = ini.number("hydrodynamics.keel-added-mass-coefficient", d.stripTheory.keelDiscCoefficient);
  // Morison drag acts on the strips of a profile: a mesh hull has none unless the file says so (an error)
  d.dragCoefficient = ini.number("hydrodynamics.drag-coefficient", d.hasMesh() ? 0.0 : d.dragCoefficient);
  d.keelDragCoefficient = ini.number("hydrodynamics.keel-drag-coefficient", d.keelDragCoefficient);
  const std::string moor = ini.choice("mooring.model", "none", {"none", "stiffness", "moordyn"});
  d.mooring = moor == "moordyn" ? FloaterMooring::MoorDyn : moor == "stiffness" ? FloaterMooring::Stiffness : FloaterMooring::None;
  d.moordynFile = ini.path("mooring.moordyn");
  d.mooringStiffness = ini.matrix("mooring.stiffness");
  d.mooringVerticalLoad = ini.number("mooring.vertical-load", 0.0);
  if (d.mooring != FloaterMooring::Stiffness && (ini.has("mooring.stiffness") || ini.has("mooring.vertical-load")))
    ini.fail(ini.has("mooring.stiffness") ? "mooring.stiffness" : "mooring.vertical-load",
             "belongs to 'mooring.model' = stiffness, but the model is " + moor);
  if (d.mooring != FloaterMooring::MoorDyn && ini.has("mooring.moordyn"))
    ini.fail("mooring.moordyn", "belongs to 'mooring.model' = moordyn, but the model is " + moor);
  d.linearDamping = ini.matrix("damping.linear");
  d.quadraticDamping = ini.matrix("damping.quadratic");
  auto action = [&](const std::string& key) {
    return ini.choice(key, "error", {"error", "warning"}) == "warning" ? CheckAction::Warning : CheckAction::Error;
  };
  d.buoyancyCheck = action("checks.buoyancy");
  d.buoyancyTolerance = ini.number("checks.buoyancy-tolerance", d.buoyancyTolerance);
  d.displacementCheck = action("checks.displacement");
  d.displacementTolerance = ini.number("checks.displacement-tolerance", d.displacementTolerance);
  if (ini.has("reference.natural-periods")) {
    const std::vector<double> t = ini.numbers("reference.natural-periods");
    if (t.size() != 6) ini.fail("reference.natural-periods", "needs six periods surge..yaw (s; 0: none), has " + std::to_string(t.size()));
    for (int k = 0; k < 6; ++k) {
      if (t[k] < 0) ini.fail("reference.natural-periods", "has a negative period");
      d.referencePeriods[k] = t[k];
    }
  }
  d.referenceSource = ini.text("reference.source", "");
  ini.rejectUnknown();
  d.validate();
  return d;
}

void writeFloaterFile(const FloaterDefinition& d, const fs::path& file, const std::string& header) {
  std::ofstream out(file);
  if (!out) throw ParameterError("floater: cannot write '" + file.string() + "'");
  auto rel = [&](const fs::path& p) { return p.empty() ? std::string() : fs::relative(p, fs::absolute(file).parent_path()).string(); };
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) out << "# " << line << "\n";
  out << "\n[floater]\nname = " << d.name << "\n\n[environment]\nwater-density = " << num(d.water.density)
      << "   # kg/m^3\ngravity = " << num(d.water.gravity) << "   # m/s^2\nwater-depth = " << num(d.waterDepth)
      << "   # m\n\n[mass]\nmass = " << num(d.mass.mass) << "   # kg\ncentre-of-gravity = "
      << num(d.mass.centreOfGravity.x()) << " " << num(d.mass.centreOfGravity.y()) << " "
      << num(d.mass.centreOfGravity.z()) << "   # m, hull frame\n";
  const Eigen::Matrix3d& i = d.mass.inertiaAboutCentreOfGravity;
  out << "inertia = " << num(i(0, 0)) << " " << num(i(1, 1)) << " " << num(i(2, 2));
  if (i(0, 1) != 0 || i(0, 2) != 0 || i(1, 2) != 0) out << " " << num(i(0, 1)) << " " << num(i(0, 2)) << " " << num(i(1, 2));
  out << "   # kg m^2 about the CG\n\n[geometry]\n";
  if (d.hasMesh()) {
    out << "mesh = " << rel(d.meshFile);
  } else {
    out << "# (z, r) stations from the keel up, hull frame [m]\nprofile =";
    for (std::size_t k = 0; k < d.profile.stations().size(); ++k)
      out << (k ? ", " : " ") << num(d.profile.stations()[k].z) << " " << num(d.profile.stations()[k].radius);
  }
  out << "\n\n[hydrodynamics]\n";
  if (d.hydrodynamics == FloaterHydrodynamics::Wamit) {
    out << "model = wamit\nwamit = " << rel(d.wamitRoot) << "\nwamit-ulen = " << num(d.wamitLength) << "\n";
    if (d.wamitDisplacedVolume > 0) out << "displaced-volume = " << num(d.wamitDisplacedVolume) << "   # m^3\n";
  } else if (d.hydrodynamics == FloaterHydrodynamics::Bem) {
    out << "model = bem\npanel-size = " << num(d.bemPanelSize) << "   # m\nwaterline-panel-size = "
        << num(d.bemWaterlinePanelSize) << "   # m (0: panel-size/4)\nfrequency-min = " << num(d.bemFrequencyMin)
        << "   # rad/s\nfrequency-max = " << num(d.bemFrequencyMax)
        << (d.bemRemoveIrregularFrequencies ? "   # rad/s, at most 5 waterline panels to a wavelength (0: 8)"
                                            : "   # rad/s, below the first irregular frequency (0: 0.9 x its estimate)")
        << "\nfrequency-count = " << d.bemFrequencyCount << "\nirregular-frequencies = "
        << (d.bemRemoveIrregularFrequencies ? "remove   # a lid on the interior free surface (docs/hydro.md section 13)"
                                            : "keep   # no lid: the table stops below the first irregular frequency")
        << "\n";
  } else {
    out << "model = strip-theory\nadded-mass-coefficient = " << num(d.stripTheory.transverseCoefficient)
        << "\nkeel-added-mass-coefficient = " << num(d.stripTheory.keelDiscCoefficient) << "\n";
  }
  out << "drag-coefficient = " << num(d.dragCoefficient) << "\nkeel-drag-coefficient = " << num(d.keelDragCoefficient)
      << "\n\n[mooring]\n";
  if (d.mooring == FloaterMooring::MoorDyn) out << "model = moordyn\nmoordyn = " << rel(d.moordynFile) << "\n";
  else if (d.mooring == FloaterMooring::Stiffness)
    out << "model = stiffness\nstiffness = " << matrixText(d.mooringStiffness) << "\nvertical-load = "
        << num(d.mooringVerticalLoad) << "   # N\n";
  else out << "model = none\n";
  if (!d.linearDamping.isZero() || !d.quadraticDamping.isZero()) {
    out << "\n[damping]\n";
    if (!d.linearDamping.isZero()) out << "linear = " << matrixText(d.linearDamping) << "\n";
    if (!d.quadraticDamping.isZero()) out << "quadratic = " << matrixText(d.quadraticDamping) << "\n";
  }
  out << "\n[checks]\nbuoyancy = " << (d.buoyancyCheck == CheckAction::Error ? "error" : "warning")
      << "\nbuoyancy-tolerance = " << num(d.buoyancyTolerance)
      << "\ndisplacement = " << (d.displacementCheck == CheckAction::Error ? "error" : "warning")
      << "\ndisplacement-tolerance = " << num(d.displacementTolerance) << "\n";
  bool anyReference = false;
  for (double t : d.referencePeriods) anyReference |= t > 0;
  if (anyReference) {
    out << "\n[reference]\nnatural-periods =";
    for (double t : d.referencePeriods) out << " " << num(t);
    out << "   # s, surge..yaw (0: not given)\n";
    if (!d.referenceSource.empty()) out << "source = " << d.referenceSource << "\n";
  }
  if (!out) throw ParameterError("floater: writing '" + file.string() + "' failed");
}

hydro::AxisymmetricRadiationOptions bemOptions(const FloaterDefinition& d) {
  hydro::AxisymmetricRadiationOptions o;
  o.waterDensity = d.water.density;
  o.gravity = d.water.gravity;
  o.waterDepth = d.waterDepth;
  o.panelSize = d.bemPanelSize;
  o.waterlinePanelSize = d.bemWaterlinePanelSize;
  o.removeIrregularFrequencies = d.bemRemoveIrregularFrequencies;
  return o;
}

double bemResolvedFrequency(const FloaterDefinition& d, double panels) {
  const double waterline = d.bemWaterlinePanelSize > 0 ? d.bemWaterlinePanelSize : 0.25 * d.bemPanelSize;
  return std::sqrt(2.0 * M_PI * d.water.gravity / (panels * waterline));
}

FloaterModel prepareFloater(const FloaterDefinition& d) {
  d.validate();
  FloaterModel m;
  m.definition = d;
  const double rho = d.water.density, g = d.water.gravity, weight = d.mass.mass * g;
  if (d.hasMesh()) {
    const hydro::MeshHydrostatics h = hydro::meshHydrostatics(d.mesh);
    m.displacement.volume = h.volume;
    m.displacement.centroidZ = h.centreOfBuoyancy.z();
    m.displacement.waterplaneArea = h.waterplaneArea;
    m.displacement.waterplaneInertia = h.waterplaneXX;
    m.displacement.waterlineRadius = std::sqrt(h.waterplaneArea / M_PI);
    m.hydrostaticStiffness = h.stiffness(rho, g);
  } else {
    m.displacement = d.profile.uprightBelow(0.0);
    m.hydrostaticStiffness = hydro::buoyancyStiffness(d.profile, d.water);
    m.addedMassInfinite = hydro::stripTheoryAddedMass(d.profile, rho, d.stripTheory);
  }
  if (d.hydrodynamics == FloaterHydrodynamics::Bem) {
    // A(w), B(w), A(0), A_inf of the wetted profile, then the same path as a WAMIT .1 file
    const auto start = std::chrono::steady_clock::now();
    const std::string at = "floater '" + d.name + "' (" + d.file.string() + "): ";
    const hydro::AxisymmetricRadiationOptions o = bemOptions(d);
    // one thread for Eigen's products: the matrices are small (about 100-500 panels), and with OpenMP threads
    // on a busy machine the set-up of the Arctic Spar took 23 s instead of 0.5 s (measured, 2 shared cores)
    struct OneEigenThread {
      int previous = Eigen::nbThreads();
      OneEigenThread() { Eigen::setNbThreads(1); }
      ~OneEigenThread() { Eigen::setNbThreads(previous); }
    } oneThread;
    const hydro::AxisymmetricRadiationSolver solver(hydro::wettedMeridian(d.profile), o);
    m.bemPanels = solver.panelCount();
    m.bemLidPanels = solver.lidPanelCount();
    m.bemIrregularFrequency = solver.irregularFrequencyEstimate();
    // without the lid the interior (irregular) frequencies are not removed: the table must stop below the first
    const double wMax = d.bemFrequencyMax > 0                ? d.bemFrequencyMax
                        : d.bemRemoveIrregularFrequencies ? bemResolvedFrequency(d, 8.0)
                                                          : 0.9 * m.bemIrregularFrequency;
    if (!d.bemRemoveIrregularFrequencies && !(wMax < m.bemIrregularFrequency))
      throw ParameterError(at + "'hydrodynamics.frequency-max' = " + num(wMax) + " rad/s is out of range: allowed (" +
                           num(d.bemFrequencyMin) + ", " + num4(m.bemIrregularFrequency) +
                           ") rad/s, below the BEM's first irregular frequency (estimated for this profile; "
                           "docs/hydro.md section 13); 0 takes 0.9 x the estimate");
    if (!(wMax > d.bemFrequencyMin))
      throw ParameterError(at + "'hydrodynamics.frequency-min' = " + num(d.bemFrequencyMin) +
                           " rad/s is out of range: allowed (0, " + num(wMax) + ") rad/s, below frequency-max");
    std::vector<double> w(std::size_t(d.bemFrequencyCount));
    for (int k = 0; k < d.bemFrequencyCount; ++k)
      w[std::size_t(k)] = d.bemFrequencyMin + k * (wMax - d.bemFrequencyMin) / (d.bemFrequencyCount - 1);
    w.back() = wMax;
    const hydro::RadiationCoefficients c = solver.solve(w);
    hydro::WamitRadiation r;
    r.frequencies = c.frequencies;
    r.addedMass = c.addedMass;
    r.damping = c.damping;
    r.addedMassZero = c.addedMassZero;
    r.addedMassInfinite = c.addedMassInfinite;
    r.hasZero = r.hasInfinite = true;
    m.wamit = std::move(r);
    m.addedMassInfinite = m.wamit->addedMassInfinite;
    m.bemSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  if (d.hydrodynamics == FloaterHydrodynamics::Wamit) {
    hydro::WamitScaling sc;
    sc.density = rho;
    sc.gravity = g;
    sc.length = d.wamitLength;
    const std::string root = d.wamitRoot.string();
    hydro::Matrix6d c;
    try {
      m.wamit = hydro::readWamitRadiation(root + ".1", sc);
      c = hydro::readWamitHydrostatics(root + ".hst", sc);
    } catch (const hydro::WamitFormatError& e) {
      throw ParameterError("floater '" + d.name + "': 'hydrodynamics.wamit' = " + root + ": " + e.what());
    }
    if (!m.wamit->hasInfinite)
      throw ParameterError("floater '" + d.name + "': " + root + ".1 has no PER = 0 rows (A_inf)");
    // WAMIT against the profile: waterplane (C33), volume moment (C55) and the displaced volume
    const double tol = d.displacementTolerance;
    auto compare = [&](const std::string& what, double wamitValue, double profileValue, const std::string& unit) {
      const double rel = std::abs(wamitValue - profileValue) / std::max(std::abs(profileValue), 1e-300);
      if (rel > tol) {
        std::ostringstream s;
        s.precision(6);
        s << what << ": WAMIT " << wamitValue << " " << unit << ", " << (d.hasMesh() ? "mesh " : "profile ")
          << profileValue << " " << unit
          << " (differ by " << 100 * rel << " %, more than checks.displacement-tolerance = " << 100 * tol << " %)";
        check(m, d.displacementCheck, s.str());
      }
    };
    const std::string geometry = d.hasMesh() ? "mesh" : "profile";
    compare("hydrostatic heave stiffness C33 (waterplane area)", c(2, 2), m.hydrostaticStiffness(2, 2), "N/m");
    compare("hydrostatic pitch stiffness C55 (rho g (I_wp + V z_B))", c(4, 4), m.hydrostaticStiffness(4, 4), "N m/rad");
    if (d.wamitDisplacedVolume > 0)
      compare("displaced volume", d.wamitDisplacedVolume, m.displacement.volume, "m^3");
    m.hydrostaticStiffness = c;
    m.addedMassInfinite = m.wamit->addedMassInfinite;
    // excitation, when the run has it: the same frequencies as the radiation file
    if (fs::exists(root + ".3")) {
      try {
        m.excitation = hydro::readWamitExcitation(root + ".3", sc);
      } catch (const hydro::WamitFormatError& e) {
        throw ParameterError("floater '" + d.name + "': 'hydrodynamics.wamit' = " + root + ": " + e.what());
      }
      const auto& a = m.wamit->frequencies;
      const auto& b = m.excitation->frequencies;
      bool same = a.size() == b.size();
      for (std::size_t k = 0; same && k < a.size(); ++k) same = std::abs(a[k] - b[k]) <= 1e-5 * a[k];
      if (!same)
        throw ParameterError("floater '" + d.name + "': " + root + ".3 has " + std::to_string(b.size()) +
                             " frequencies, " + root + ".1 " + std::to_string(a.size()) + ", or they differ: one WAMIT "
                             "run gives both");
    }
  }
  // the mooring at rest
  if (d.mooring == FloaterMooring::Stiffness) {
    m.mooringStiffness = d.mooringStiffness;
    m.mooringVerticalLoad = d.mooringVerticalLoad;
  } else if (d.mooring == FloaterMooring::MoorDyn) {
    m.moordyn = mooring::readMoorDynFile(d.moordynFile);
    const mooring::MooringEnvironment& env = m.moordyn->config.environment;
    auto same = [&](const std::string& what, double fileValue, double value) {
      if (std::abs(fileValue - value) > 1e-9 * std::abs(value))
        throw ParameterError("floater '" + d.name + "': the MoorDyn file " + d.moordynFile.string() + " has " + what +
                             " = " + num(fileValue) + ", the definition " + num(value) + "; make them agree");
    };
    same("water depth", env.waterDepth, d.waterDepth);
    same("water density", env.waterDensity, rho);
    same("gravity", env.gravity, g);
    mooring::MooringSystemConfig c = m.moordyn->config;
    c.model = mooring::MooringModel::QuasiStaticCatenary;
    const mooring::MooringSystem statics(c);
    m.mooringVerticalLoad = -statics.staticWrench(Eigen::Isometry3d::Identity())(2);
    m.mooringStiffness = statics.stiffness(Eigen::Isometry3d::Identity());
  }
  // weight + mooring pull against buoyancy
  const double buoyancy = rho * g * m.displacement.volume;
  const double imbalance = buoyancy - weight - m.mooringVerticalLoad;
  if (std::abs(imbalance) > d.buoyancyTolerance * weight) {
    std::ostringstream s;
    s.precision(6);
    s << "weight plus mooring vertical load " << weight + m.mooringVerticalLoad << " N (weight " << weight
      << " N, mooring " << m.mooringVerticalLoad << " N) against buoyancy rho g V = " << buoyancy << " N (V = "
      << m.displacement.volume << " m^3): they differ by " << 100 * imbalance / weight
      << " % of the weight, more than checks.buoyancy-tolerance = " << 100 * d.buoyancyTolerance << " %";
    check(m, d.buoyancyCheck, s.str());
  }
  // linear periods: weight restoring -m g zG in roll and pitch
  hydro::Matrix6d k = m.hydrostaticStiffness + m.mooringStiffness;
  k(3, 3) -= weight * d.mass.centreOfGravity.z();
  k(4, 4) -= weight * d.mass.centreOfGravity.z();
  m.naturalPeriods = coupledPeriods(d.mass.rigidBodyMatrix(), k, m.wamit ? &*m.wamit : nullptr, m.addedMassInfinite);
  m.singleDofPeriods = singleDofPeriods(d.mass.rigidBodyMatrix(), k, m.wamit ? &*m.wamit : nullptr, m.addedMassInfinite);
  return m;
}

std::string writeFloaterHydrodynamics(const FloaterModel& m, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const hydro::WamitRadiation* w = m.wamit ? &*m.wamit : nullptr;
  const double rho = m.definition.water.density;
  // the pairs that carry anything: A(inf), A(0), or any A(w), B(w) above round-off of the largest entry
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double largest = std::abs(m.addedMassInfinite(i, j)), scale = std::abs(m.addedMassInfinite(i, i));
      if (w) {
        largest = std::max(largest, std::abs(w->addedMassZero(i, j)));
        for (std::size_t f = 0; f < w->frequencies.size(); ++f) {
          largest = std::max({largest, std::abs(w->addedMass[f](i, j)), std::abs(w->damping[f](i, j))});
          scale = std::max({scale, std::abs(w->addedMass[f](i, i)), std::abs(w->damping[f](i, i))});
        }
      }
      if (largest > 1e-12 * std::max(scale, 1.0) && largest > 0) pairs.emplace_back(i, j);
    }
  // WAMIT's nondimensional Abar = A / (rho L^k), Bbar = B / (rho omega L^k), written with ULEN L = 1 m: rho alone
  auto unitScale = [&](int, int) { return rho; };
  {
    std::ofstream out(dir / "hydrodynamics.1");
    if (!out) throw std::runtime_error("cannot write '" + (dir / "hydrodynamics.1").string() + "'");
    out << std::scientific << std::setprecision(9);
    auto row = [&](double per, int i, int j, double a, const double* b) {
      out << std::setw(17) << per << ' ' << std::setw(5) << i + 1 << ' ' << std::setw(5) << j + 1 << ' ' << std::setw(17)
          << a / unitScale(i, j);
      if (b) out << ' ' << std::setw(17) << *b;
      out << '\n';
    };
    if (w && w->hasZero)
      for (const auto& [i, j] : pairs) row(-1.0, i, j, w->addedMassZero(i, j), nullptr);
    for (const auto& [i, j] : pairs) row(0.0, i, j, m.addedMassInfinite(i, j), nullptr);
    if (w)
      for (std::size_t f = w->frequencies.size(); f-- > 0;) {
        const double omega = w->frequencies[f];
        for (const auto& [i, j] : pairs) {
          const double b = w->damping[f](i, j) / (unitScale(i, j) * omega);
          row(2 * M_PI / omega, i, j, w->addedMass[f](i, j), &b);
        }
      }
    if (!out) throw std::runtime_error("error writing '" + (dir / "hydrodynamics.1").string() + "'");
  }
  {
    std::ofstream out(dir / "hydrodynamics.csv");
    if (!out) throw std::runtime_error("cannot write '" + (dir / "hydrodynamics.csv").string() + "'");
    auto unit = [](int i, int j, bool damping) {
      const int k = (i >= 3) + (j >= 3);
      return std::string(k == 0 ? "kg" : k == 1 ? "kgm" : "kgm2") + (damping ? "_s" : "");
    };
    out << "omega_rad_s,period_s";
    for (const auto& [i, j] : pairs) out << ",A" << i + 1 << j + 1 << "_" << unit(i, j, false);
    for (const auto& [i, j] : pairs) out << ",B" << i + 1 << j + 1 << "_" << unit(i, j, true);
    out << "\n" << std::setprecision(10);
    auto line = [&](double omega, double per, const hydro::Matrix6d& a, const hydro::Matrix6d* b) {
      out << omega << ',' << per;
      for (const auto& [i, j] : pairs) out << ',' << a(i, j);
      for (const auto& [i, j] : pairs) out << ',' << (b ? (*b)(i, j) : 0.0);
      out << '\n';
    };
    if (w && w->hasZero) line(0.0, INFINITY, w->addedMassZero, nullptr);
    if (w)
      for (std::size_t f = 0; f < w->frequencies.size(); ++f)
        line(w->frequencies[f], 2 * M_PI / w->frequencies[f], w->addedMass[f], &w->damping[f]);
    line(INFINITY, 0.0, m.addedMassInfinite, nullptr);
  }
  // the summary: every DOF's A_ii(inf), then A_ii and B_ii at up to 6 frequencies spread over the range
  std::ostringstream s;
  s.precision(5);
  s << "hydrodynamic coefficients (" << pairs.size() << " nonzero DOF pairs"
    << (w ? ", " + std::to_string(w->frequencies.size()) + " frequencies" : std::string(", strip theory: A_inf only, no radiation damping"))
    << "):\n  A_ii(inf):";
  for (int i = 0; i < 6; ++i) s << " A" << i + 1 << i + 1 << " " << m.addedMassInfinite(i, i);
  s << "  [kg, kg m^2]\n";
  if (w && !w->frequencies.empty()) {
    const std::size_t n = w->frequencies.size(), shown = std::min<std::size_t>(6, n);
    s << "  omega [rad/s]";
    for (int i = 0; i < 6; ++i) s << "  A" << i + 1 << i + 1 << " B" << i + 1 << i + 1;
    s << "\n";
    for (std::size_t k = 0; k < shown; ++k) {
      const std::size_t f = shown > 1 ? k * (n - 1) / (shown - 1) : 0;
      s << "  " << w->frequencies[f];
      for (int i = 0; i < 6; ++i) s << "  " << w->addedMass[f](i, i) << " " << w->damping[f](i, i);
      s << "\n";
    }
  }
  s << "  (surge .. yaw; all pairs and frequencies in " << (dir / "hydrodynamics.1").string()
    << " and hydrodynamics.csv)\n";
  return s.str();
}

std::array<double, 6> FloaterModel::staticRestoring() const {
  std::array<double, 6> k{};
  const double weightArm = definition.mass.mass * definition.water.gravity * definition.mass.centreOfGravity.z();
  for (int i = 0; i < 6; ++i) k[i] = hydrostaticStiffness(i, i) + mooringStiffness(i, i) - (i == 3 || i == 4 ? weightArm : 0.0);
  return k;
}

std::vector<std::string> FloaterModel::staticInstabilities() const {
  std::vector<std::string> out;
  const auto k = staticRestoring();
  const double buoyancy = definition.water.density * definition.water.gravity * displacement.volume;
  for (int i : {2, 3, 4}) {
    if (k[i] > 0) continue;
    std::ostringstream m;
    m.precision(6);
    m << kDof[i] << ": ";
    if (i == 2) {
      m << "C33 + K33 = " << k[i] << " N/m";
    } else {
      const double hydrostatic = k[i] - mooringStiffness(i, i);
      m << "C" << i + 1 << i + 1 << " + K" << i + 1 << i + 1 << " - m g z_G = " << k[i] << " N m/rad (GM = "
        << (buoyancy > 0 ? hydrostatic / buoyancy : NAN) << " m: z_G = " << definition.mass.centreOfGravity.z()
        << " m is above the metacentre)";
    }
    m << "; statically unstable, so no natural period exists in it";
    out.push_back(m.str());
  }
  return out;
}

void FloaterModel::requireStaticStability(const std::string& use) const {
  const auto unstable = staticInstabilities();
  if (unstable.empty()) return;
  std::string m = "floater '" + definition.name + "' (" + definition.file.string() + ") is statically unstable: ";
  for (std::size_t k = 0; k < unstable.size(); ++k) m += (k ? "; " : "") + unstable[k];
  throw ParameterError(m + ". " + use + " needs a floater that rests upright (icebond floater check shows its "
                       "static restoring)");
}

std::string FloaterModel::report() const {
  const FloaterDefinition& d = definition;
  std::ostringstream s;
  s.precision(6);
  s << "floater '" << d.name << "' (" << d.file.string() << ")\n"
    << "  mass " << d.mass.mass << " kg, CG (" << d.mass.centreOfGravity.transpose() << ") m; profile V = "
    << displacement.volume << " m^3, z_B = " << displacement.centroidZ << " m, A_wp = " << displacement.waterplaneArea
    << " m^2\n  hydrodynamics: "
    << (d.hydrodynamics == FloaterHydrodynamics::Wamit ? "WAMIT " + d.wamitRoot.string()
        : d.hydrodynamics == FloaterHydrodynamics::Bem
            ? "radiation BEM (" + std::to_string(bemPanels) + " panels, " +
                  std::to_string(wamit ? wamit->frequencies.size() : 0) + " frequencies " +
                  (wamit ? num4(wamit->frequencies.front()) + "-" + num4(wamit->frequencies.back()) : std::string()) +
                  (d.bemRemoveIrregularFrequencies
                       ? " rad/s, irregular frequencies removed by a lid of " + std::to_string(bemLidPanels) +
                             " panels (without it the first at ~" + num4(bemIrregularFrequency) + " rad/s)"
                       : " rad/s, first irregular frequency ~" + num4(bemIrregularFrequency) + " rad/s") +
                  "; computed in " + num4(bemSeconds) + " s)"
            : std::string("strip theory"))
    << "; A11 = " << addedMassInfinite(0, 0) << " kg, A33 = " << addedMassInfinite(2, 2) << " kg (A_inf)\n";
  if (excitation)
    s << "  excitation (.3): " << excitation->frequencies.size() << " frequencies x " << excitation->headings.size()
      << " headings, read and checked (IceBond's scenes have no waves)\n";
  s
    << "  mooring: "
    << (d.mooring == FloaterMooring::MoorDyn     ? "MoorDyn " + d.moordynFile.string()
        : d.mooring == FloaterMooring::Stiffness ? std::string("6x6 stiffness")
                                                 : std::string("none"))
    << "; vertical load at rest " << mooringVerticalLoad << " N, K11 = " << mooringStiffness(0, 0) << " N/m\n"
    << "  linear natural periods [s]:";
  for (int i = 0; i < 6; ++i) s << " " << kDof[i] << " " << naturalPeriods[i];
  const auto k = staticRestoring();
  const double buoyancy = d.water.density * d.water.gravity * displacement.volume;
  s << "\n  static restoring: heave " << k[2] << " N/m, roll " << k[3] << " N m/rad, pitch " << k[4]
    << " N m/rad (with the mooring and the weight's -m g z_G); GM roll " << (k[3] - mooringStiffness(3, 3)) / buoyancy
    << " m, pitch " << (k[4] - mooringStiffness(4, 4)) / buoyancy << " m\n";
  for (const auto& w : warnings) s << "  warning: " << w << "\n";
  return s.str();
}

btx::HullBodyDef floaterHullDef(const FloaterModel& m, const ice::Material* iceMaterial) {
  btx::HullBodyDef def;
  def.profile = m.definition.profile;
  if (m.definition.hasMesh()) def.convexHullPoints = m.definition.mesh.vertices;
  def.mass = m.definition.mass;
  def.addedMassInfinite = m.addedMassInfinite;
  def.iceMaterial = iceMaterial;
  return def;
}

void addFloaterLoads(btx::HullBody& hull, const FloaterModel& m, const FloaterLoadOptions& o) {
  const FloaterDefinition& d = m.definition;
  if (o.nonlinearHydrostatics) {
    if (d.hasMesh())
      throw ParameterError("floater '" + d.name + "': nonlinear hydrostatics need a (z, r) profile, not a mesh");
    hull.addLoad(std::make_unique<hydro::NonlinearBuoyancy>(d.profile, d.water));
  } else {
    hydro::Vector6d f0 = hydro::Vector6d::Zero();
    f0(2) = d.water.density * d.water.gravity * m.displacement.volume;
    hull.addLoad(std::make_unique<hydro::LinearHydrostatics>(m.hydrostaticStiffness, f0));
  }
  if (!d.hasMesh()) {
    hydro::MorisonOptions mo;
    mo.waterDensity = d.water.density;
    mo.dragCoefficient = d.dragCoefficient;
    mo.keelDragCoefficient = d.keelDragCoefficient;
    hull.addLoad(std::make_unique<hydro::MorisonDrag>(d.profile, mo));
  }
  if (m.wamit)
    hull.addLoad(std::make_unique<hydro::RadiationMemory>(hydro::RetardationFunction::fromDamping(
        m.wamit->frequencies, m.wamit->damping, o.radiationSampleInterval, o.radiationMemory)));
  if (m.moordyn) {
    requireRange("mooring-settle", o.mooringSettle, 0.0, true, 1e4, true);
    mooring::MooringSystemConfig c = m.moordyn->config;
    c.model = o.mooringModel;
    auto system = std::make_unique<mooring::MooringSystem>(c, hull.state().pose);
    if (c.model == mooring::MooringModel::LumpedMass && o.mooringSettle > 0)
      system->settle(hull.state().pose, o.mooringSettle, 0.5);
    hull.addLoad(std::move(system));
  } else if (d.mooring == FloaterMooring::Stiffness) {
    // F = F0 - K x about the reference point, F0 the vertical pull at rest (a linearized mooring)
    hydro::Vector6d f0 = hydro::Vector6d::Zero();
    f0(2) = -d.mooringVerticalLoad;
    hull.addLoad(std::make_unique<hydro::LinearHydrostatics>(d.mooringStiffness, f0, "mooring-linear"));
  }
  if (!d.linearDamping.isZero() || !d.quadraticDamping.isZero())
    hull.addLoad(std::make_unique<hydro::LinearQuadraticDamping>(d.linearDamping, d.quadraticDamping));
}

fs::path shippedFloaterDirectory() {
  if (const char* env = std::getenv("ICEBOND_FLOATER_DIR")) return env;
  // the source tree's (a build), else the installed one next to the binary (<prefix>/share/icebond)
  if (fs::is_directory(ICEBOND_FLOATER_DIR)) return ICEBOND_FLOATER_DIR;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "icebond" / "floaters";
    if (fs::is_directory(installed)) return installed;
  }
  return ICEBOND_FLOATER_DIR;
}
fs::path arcticSparFloaterFile() { return shippedFloaterDirectory() / "arctic_spar" / "arctic_spar.ini"; }
fs::path resolveFloaterFile(const std::string& value) {
  if (value == "arctic-spar") return arcticSparFloaterFile();
  return value;
}

}  // namespace icebond::scenes
