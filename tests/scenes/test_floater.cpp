// Floater definition files (floater/floater.h): the shipped Arctic Spar is the design calculation's
// output, uses the radiation BEM (model = bem) with keel drag, and its strip-theory copy reproduces the
// built-in design bit for bit; its BEM heave decay has the frequency-domain damping and its pitch decay the
// period of its kernel; bad BEM keys are refused by name; profiles of any body of revolution give the
// analytic volume and waterplane; each consistency check trips with both values; the parser refuses
// damaged files with the key and line; OC3-Hywind built from its files alone has the published periods.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <functional>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hydro/radiation_memory.h"
#include "hydro/triangle_mesh.h"
#include "hydro/wamit_reader.h"
#include "common/validation.h"
#include "mooring/moordyn_reader.h"
#include "floater/arctic_spar.h"
#include "floater/floater.h"
#include "scenes/free_decay_scene.h"
#include "../test_support.h"

using namespace icebond;
using namespace icebond::scenes;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("icebond_test_floater_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using icebond::testing::fileText;

fs::path writeFile(const fs::path& f, const std::string& text) {
  std::ofstream(f) << text;
  return f;
}

// A minimal valid definition: a vertical cylinder of radius 5 m, draft 20 m, freely floating.
std::string cylinderText(double mass) {
  std::ostringstream s;
  s.precision(17);
  s << "[floater]\nname = test cylinder\n[environment]\nwater-density = 1025\ngravity = 9.81\nwater-depth = 200\n"
       "[mass]\nmass = " << mass << "\ncentre-of-gravity = 0 0 -15\ninertia = 4e8 4e8 1e7\n"
       "[geometry]\nprofile = -20 5, 5 5\n";
  return s.str();
}
const double kCylinderMass = 1025.0 * M_PI * 25.0 * 20.0;  // floats at 20 m draft

// The shipped Arctic Spar with strip theory and no keel drag: the built-in design's hydrodynamics
// (floater=design), to compare the two paths bit for bit. Everything else is the shipped file's.
fs::path stripTheoryArcticSpar(const fs::path& dir) {
  FloaterDefinition f = readFloaterFile(arcticSparFloaterFile());
  f.hydrodynamics = FloaterHydrodynamics::StripTheory;
  f.keelDragCoefficient = SparLoadOptions().keelDragCoefficient;
  f.mass = designArcticSparWithMooring().hull.massProperties;  // the KG solved with strip theory (the file's: BEM)
  const fs::path file = dir / "arctic_spar_strip_theory.ini";
  writeFloaterFile(f, file, "the shipped Arctic Spar with the built-in design's strip theory (test copy)");
  return file;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Floater, ShippedArcticSparFilesAreTheDesignCalculationsOutput) {
  const fs::path d = scratch("shipped");
  writeArcticSparFloater(d);
  for (const char* f : {"arctic_spar.ini", "arctic_spar_mooring.dat"})
    EXPECT_EQ(fileText(d / f), fileText(arcticSparFloaterFile().parent_path() / f))
        << f << " differs from the design: regenerate with `icebond floater write-arctic-spar floaters/arctic_spar`";
}

// The shipped file's KG is solved with its own BEM A(w) at the paper's pitch frequency: its linear 6-DOF
// pitch period (A(w) at the mode's own frequency) is Table 2's 39.0 s within 0.1 % (measured 39.0001 s;
// with strip theory's KG it was 37.6 s), and only the centre of gravity differs from the strip-theory design.
TEST(Floater, ShippedArcticSparHasThePapersPitchPeriodWithItsBem) {
  const FloaterModel m = prepareFloater(readFloaterFile(arcticSparFloaterFile()));
  EXPECT_NEAR(m.naturalPeriods[4], 39.0, 0.001 * 39.0);
  EXPECT_NEAR(m.naturalPeriods[3], 39.0, 0.001 * 39.0);
  const ArcticSparDesign strip = designArcticSparWithMooring().hull;
  EXPECT_EQ(m.definition.mass.mass, strip.massProperties.mass);
  EXPECT_EQ(m.definition.mass.inertiaAboutCentreOfGravity, strip.massProperties.inertiaAboutCentreOfGravity);
  EXPECT_GT(m.definition.mass.centreOfGravity.z(), strip.zG) << "the BEM's smaller A55 needs a higher CG for 39 s";
}

TEST(Floater, MooringThroughTheMoorDynFileIsTheDesignsBitForBit) {
  const CoupledArcticSparDesign c = designArcticSparWithMooring();
  std::stringstream file;
  mooring::writeMoorDyn(c.mooring.config, file, "round trip");
  const mooring::MooringSystemConfig back = mooring::parseMoorDyn(file, "round trip").config;
  const mooring::MooringSystemConfig& a = c.mooring.config;
  ASSERT_EQ(back.lines.size(), a.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    const auto &x = a.lines[i], &y = back.lines[i];
    EXPECT_EQ(x.anchor, y.anchor);
    EXPECT_EQ(x.fairlead, y.fairlead);
    EXPECT_EQ(x.unstretchedLength, y.unstretchedLength);
    EXPECT_EQ(x.segmentCount, y.segmentCount);
    EXPECT_EQ(x.properties.diameter, y.properties.diameter);
    EXPECT_EQ(x.properties.massPerLength, y.properties.massPerLength);
    EXPECT_EQ(x.properties.axialStiffness, y.properties.axialStiffness);
    EXPECT_EQ(x.properties.internalDampingRatio, y.properties.internalDampingRatio);
    EXPECT_EQ(x.properties.normalDragCoefficient, y.properties.normalDragCoefficient);
    EXPECT_EQ(x.properties.tangentialDragCoefficient, y.properties.tangentialDragCoefficient);
    EXPECT_EQ(x.properties.normalAddedMassCoefficient, y.properties.normalAddedMassCoefficient);
    EXPECT_EQ(x.properties.tangentialAddedMassCoefficient, y.properties.tangentialAddedMassCoefficient);
  }
  EXPECT_EQ(a.environment.waterDepth, back.environment.waterDepth);
  EXPECT_EQ(a.environment.gravity, back.environment.gravity);
  EXPECT_EQ(a.environment.waterDensity, back.environment.waterDensity);
  EXPECT_EQ(a.environment.seabedStiffness, back.environment.seabedStiffness);
  EXPECT_EQ(a.environment.seabedDamping, back.environment.seabedDamping);
}

TEST(Floater, ArcticSparFileWithStripTheoryReproducesTheBuiltInDesignFreeDecayBitwise) {
  const fs::path d = scratch("free_decay");
  for (SparMooring mooring : {SparMooring::Catenary, SparMooring::LumpedMass}) {
    FreeDecaySetup s;
    s.dof = 4;  // pitch: surge, pitch, the mooring and the drag all move
    s.offset = 2.0;
    s.duration = 20.0;
    s.mooring = mooring;
    s.mooringSettle = 5.0;
    runFreeDecay(s, (d / "design.csv").string());
    s.floaterFile = stripTheoryArcticSpar(d).string();
    const FreeDecayResult r = runFreeDecay(s, (d / "file.csv").string());
    EXPECT_EQ(r.floaterName, "Arctic Spar");
    const std::string design = fileText(d / "design.csv"), file = fileText(d / "file.csv");
    ASSERT_GT(design.size(), 1000u);
    EXPECT_EQ(design, file) << "mooring model " << int(mooring);
  }
}

TEST(Floater, ArcticSparFileWithStripTheoryReproducesTheBuiltInDesignSparIceBitwise) {
  const fs::path d = scratch("spar_ice");
  const std::string common = " --threads 1 --set duration=0.12 --set domain-width=12 --set upstream-length=6";
  const std::string strip = stripTheoryArcticSpar(d).string();
  for (const std::string f : {"design", "arctic-spar"}) {
    const auto r = icebond::testing::runCli("run spar-ice --out " + (d / f).string() + common + " --set floater=" +
                                            (f == "design" ? f : strip));
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const std::string a = fileText(d / "design" / "timeseries.csv"), b = fileText(d / "arctic-spar" / "timeseries.csv");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(fileText(d / "design" / "broken_bonds.csv"), fileText(d / "arctic-spar" / "broken_bonds.csv"));
}

// The shipped default: the radiation BEM of the profile with the lid that removes the irregular frequencies
// (the same table as the study's floaters/arctic_spar/arctic_spar_bem.1, written by the solver with these
// settings: 1e-6, the .1 file's digits), 200 frequencies 0.02-4 rad/s, through and beyond the first irregular
// frequency of the solver without the lid (1.05 rad/s), and the keel drag of floater/arctic_spar.h.
TEST(Floater, ShippedArcticSparUsesTheBemCoefficientsAndKeelDrag) {
  const FloaterModel m = prepareFloater(readFloaterFile(arcticSparFloaterFile()));
  EXPECT_EQ(m.definition.hydrodynamics, FloaterHydrodynamics::Bem);
  EXPECT_TRUE(m.definition.bemRemoveIrregularFrequencies);
  EXPECT_EQ(m.definition.keelDragCoefficient, kArcticSparKeelDragCoefficient);
  ASSERT_TRUE(m.wamit);
  ASSERT_EQ(m.wamit->frequencies.size(), 200u);
  EXPECT_DOUBLE_EQ(m.wamit->frequencies.front(), 0.02);
  EXPECT_DOUBLE_EQ(m.wamit->frequencies.back(), 4.0);
  EXPECT_GT(m.wamit->frequencies.back(), 3.0 * m.bemIrregularFrequency);
  EXPECT_NEAR(m.bemIrregularFrequency, 1.05, 0.005);  // docs/hydro.md section 13
  EXPECT_EQ(m.addedMassInfinite, m.wamit->addedMassInfinite);  // A_inf is the mass matrix's
  const hydro::WamitRadiation study =
      hydro::readWamitRadiation(arcticSparFloaterFile().parent_path() / "arctic_spar_bem.1");
  ASSERT_EQ(study.frequencies.size(), m.wamit->frequencies.size());
  for (std::size_t f = 0; f < study.frequencies.size(); ++f) {
    EXPECT_NEAR(m.wamit->frequencies[f], study.frequencies[f], 1e-6 * study.frequencies[f]);
    for (auto [i, j] : {std::pair{0, 0}, std::pair{2, 2}, std::pair{4, 4}, std::pair{0, 4}}) {
      EXPECT_NEAR(m.wamit->addedMass[f](i, j), study.addedMass[f](i, j), 1e-6 * std::abs(study.addedMass[f](i, j)));
      EXPECT_NEAR(m.wamit->damping[f](i, j), study.damping[f](i, j), 1e-6 * std::abs(study.damping[f](i, j)) + 1e-3);
    }
  }
}

// Scene-level heave free decay of the Arctic Spar with its BEM kernel and the keel drag off (radiation is
// then heave's only damping: the strips' Morison drag acts normal to the axis, the catenaries are
// quasi-static): it decays, with the frequency-domain damping ratio zeta = B33(w_n) / (2 (M + A33(w_n)) w_n)
// within 10 %, w_n the fixed point of w^2 (M + A33(w)) = C33 + K33 (the mooring's), A33 and B33
// interpolated linearly in the computed table (measured 0.003408 against 0.003462, -1.6 %). The period is within
// 1 % of 2 pi / w_n (the kernel of the table to 4 rad/s carries all but 1.5e4 kg of A33(w_n) - A_inf, the table's
// own tail above 4 rad/s, now that A_inf has the sea bed's images; with the deep-water A_inf it lacked 2.2e5 kg
// and the period was -0.05 %; docs/hydro.md section 14). The shipped keel drag then adds damping.
TEST(Floater, ArcticSparBemHeaveDecayHasTheRadiationDampingOfItsCoefficients) {
  const fs::path d = scratch("bem_heave");
  FloaterDefinition f = readFloaterFile(arcticSparFloaterFile());
  f.keelDragCoefficient = 0.0;
  const fs::path file = d / "radiation_only.ini";
  writeFloaterFile(f, file, "the shipped Arctic Spar without keel drag (test copy)");
  const FloaterModel m = prepareFloater(readFloaterFile(file));
  ASSERT_TRUE(m.wamit);
  const std::vector<double>& w = m.wamit->frequencies;
  auto at = [&](const std::vector<hydro::Matrix6d>& table, double omega) {
    std::size_t k = 1;
    while (k + 1 < w.size() && w[k] < omega) ++k;
    const double t = (omega - w[k - 1]) / (w[k] - w[k - 1]);
    return (1 - t) * table[k - 1](2, 2) + t * table[k](2, 2);
  };
  const double mass = f.mass.mass, stiffness = m.hydrostaticStiffness(2, 2) + m.mooringStiffness(2, 2);
  double wn = std::sqrt(stiffness / (mass + m.addedMassInfinite(2, 2)));
  for (int it = 0; it < 60; ++it) wn = std::sqrt(stiffness / (mass + at(m.wamit->addedMass, wn)));
  const double zeta = at(m.wamit->damping, wn) / (2.0 * (mass + at(m.wamit->addedMass, wn)) * wn);
  FreeDecaySetup s;
  s.floaterFile = file.string();
  s.dof = 2;
  s.offset = 2.0;
  s.duration = 8 * 2 * M_PI / wn;
  s.mooring = SparMooring::Catenary;
  const FreeDecayResult r = runFreeDecay(s);
  ASSERT_TRUE(r.estimate.valid());
  RecordProperty("heave_zeta_measured", std::to_string(r.estimate.dampingRatio));
  RecordProperty("heave_zeta_predicted", std::to_string(zeta));
  EXPECT_GT(r.estimate.dampingRatio, 0.0);
  EXPECT_NEAR(r.estimate.dampingRatio / zeta, 1.0, 0.10) << "measured " << r.estimate.dampingRatio << ", predicted " << zeta;
  EXPECT_NEAR(r.estimate.period, 2 * M_PI / wn, 0.01 * 2 * M_PI / wn);
  s.floaterFile = arcticSparFloaterFile().string();  // with the keel drag
  const FreeDecayResult keel = runFreeDecay(s);
  ASSERT_TRUE(keel.estimate.valid());
  EXPECT_GT(keel.estimate.dampingRatio, r.estimate.dampingRatio);
}

// The shipped Arctic Spar's pitch decay (2 deg, BEM kernel, keel drag, catenary lines) against the linear
// surge-pitch model (2 DOF about the reference point: M_rb + A, hydrostatics - m g z_G, the mooring's 6x6
// stiffness at rest) with the added mass the time-domain model carries, A_inf + (A - A_inf) of the kernel
// (Ogilvie 1964, RetardationFunction::addedMassMinusInfinite, the scene's 0.05 s and 200 s), at the mode's own
// frequency: within 0.5 % (measured 39.042 s in 5 periods against 38.997 s, +0.12 %). With the table's A(w) the
// prediction is 39.000 s: since the table goes on to 4 rad/s (the lid), the kernel carries A(w) - A_inf to 0.01 %
// in pitch (with the table cut at 0.95 rad/s it was 38.6 s against 39.00 s; docs/floaters.md).
TEST(Floater, ArcticSparBemPitchDecayHasThePeriodOfItsKernel) {
  const FloaterModel m = prepareFloater(readFloaterFile(arcticSparFloaterFile()));
  ASSERT_TRUE(m.wamit);
  FreeDecaySetup s;
  s.floaterFile = arcticSparFloaterFile().string();
  s.dof = 4;
  s.offset = 2.0;
  s.mooring = SparMooring::Catenary;
  const hydro::RetardationFunction kernel = hydro::RetardationFunction::fromDamping(
      m.wamit->frequencies, m.wamit->damping, s.radiationSampleInterval, s.radiationMemory);
  const hydro::Matrix6d rigid = m.definition.mass.rigidBodyMatrix();
  hydro::Matrix6d k = m.hydrostaticStiffness + m.mooringStiffness;
  k(4, 4) -= m.definition.mass.mass * m.definition.water.gravity * m.definition.mass.centreOfGravity.z();
  auto pitchPeriod = [&](const std::function<hydro::Matrix6d(double)>& addedMass) {
    double w = 2 * M_PI / 39.0;
    for (int it = 0; it < 60; ++it) {
      const hydro::Matrix6d mm = rigid + addedMass(w);
      Eigen::Matrix2d a, b;
      a << k(0, 0), 0.5 * (k(0, 4) + k(4, 0)), 0.5 * (k(0, 4) + k(4, 0)), k(4, 4);
      b << mm(0, 0), 0.5 * (mm(0, 4) + mm(4, 0)), 0.5 * (mm(0, 4) + mm(4, 0)), mm(4, 4);
      // the pitch mode is the faster of the two (surge: about 270 s)
      w = std::sqrt(Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d>(a, b).eigenvalues().maxCoeff());
    }
    return 2 * M_PI / w;
  };
  const double kernelPeriod = pitchPeriod([&](double w) -> hydro::Matrix6d { return m.addedMassInfinite + kernel.addedMassMinusInfinite(w); });
  const double tablePeriod = pitchPeriod([&](double w) {
    const auto& f = m.wamit->frequencies;
    std::size_t i = 1;
    while (i + 1 < f.size() && f[i] < w) ++i;
    const double t = (w - f[i - 1]) / (f[i] - f[i - 1]);
    return hydro::Matrix6d((1 - t) * m.wamit->addedMass[i - 1] + t * m.wamit->addedMass[i]);
  });
  EXPECT_NEAR(tablePeriod, m.naturalPeriods[4], 0.002 * m.naturalPeriods[4]) << "2-DOF reduction vs the 6-DOF model";
  EXPECT_NEAR(kernelPeriod, tablePeriod, 0.001 * tablePeriod) << "the kernel's A(w) against the table's";
  s.duration = 5 * kernelPeriod;
  const FreeDecayResult r = runFreeDecay(s);
  ASSERT_TRUE(r.estimate.valid());
  RecordProperty("pitch_period_s", std::to_string(r.estimate.period));
  RecordProperty("pitch_period_kernel_s", std::to_string(kernelPeriod));
  RecordProperty("pitch_period_table_s", std::to_string(tablePeriod));
  EXPECT_NEAR(r.estimate.period, kernelPeriod, 0.005 * kernelPeriod)
      << "table A(w): " << tablePeriod << " s, kernel: " << kernelPeriod << " s";
  EXPECT_GT(r.estimate.dampingRatio, 0.0);
}

// The BEM's keys: each bad value is refused naming the key, the value and the allowed range; the keys
// belong to model = bem. With the lid (irregular-frequencies = remove, the default) frequency-max may go up to
// 5 waterline panels to a deep-water wavelength (0 takes 8: with panel-size 1, 0.25 m at the waterline, 5.551 and
// 7.022 rad/s, g = 9.81); without it (keep) the table must stop below the first irregular frequency (for this cylinder,
// radius 5 m, draft 20 m: sqrt(g k coth(k T)), k = 2.405/5, = 2.17 rad/s; 0 takes 0.9 of it).
TEST(Floater, BemKeysAreCheckedByName) {
  const fs::path d = scratch("bem_keys");
  const std::string base = cylinderText(kCylinderMass) + "[hydrodynamics]\nmodel = bem\n";
  auto err = [&](const std::string& text, bool prepare) {
    return errorOf([&] {
      const FloaterDefinition f = readFloaterFile(writeFile(d / "bem.ini", text));
      if (prepare) prepareFloater(f);
    });
  };
  const FloaterModel ok = prepareFloater(readFloaterFile(writeFile(d / "ok.ini", base + "panel-size = 1\n")));
  ASSERT_TRUE(ok.wamit);
  EXPECT_TRUE(ok.definition.bemRemoveIrregularFrequencies);
  EXPECT_NEAR(ok.bemIrregularFrequency, 2.17, 0.01);
  const double g = ok.definition.water.gravity;
  EXPECT_NEAR(ok.wamit->frequencies.back(), std::sqrt(2 * M_PI * g / (8 * 0.25)), 1e-12);  // frequency-max = 0
  EXPECT_NEAR(bemResolvedFrequency(ok.definition, 5.0), std::sqrt(2 * M_PI * g / (5 * 0.25)), 1e-12);
  EXPECT_NEAR(bemResolvedFrequency(ok.definition, 5.0), 7.022, 0.001);
  EXPECT_EQ(ok.wamit->frequencies.size(), 50u);
  const FloaterModel kept = prepareFloater(
      readFloaterFile(writeFile(d / "kept.ini", base + "panel-size = 1\nirregular-frequencies = keep\n")));
  ASSERT_TRUE(kept.wamit);
  EXPECT_FALSE(kept.definition.bemRemoveIrregularFrequencies);
  EXPECT_NEAR(kept.wamit->frequencies.back(), 0.9 * kept.bemIrregularFrequency, 1e-12);  // frequency-max = 0
  // each bad file, whether the error comes when the floater is prepared, and what the message must name
  struct Case {
    std::string text;
    bool prepare;
    std::vector<std::string> names;
  };
  const Case cases[] = {
      {base + "panel-size = 0\n", false, {"'hydrodynamics.panel-size' = 0", "(0, 50]"}},
      {base + "waterline-panel-size = 3\n", false, {"'hydrodynamics.waterline-panel-size' = 3", "[0, 2]"}},
      {base + "frequency-count = 2.5\n", false, {"'hydrodynamics.frequency-count'", "2.5", "[2, 2000]"}},
      {base + "frequency-min = -0.1\n", false, {"'hydrodynamics.frequency-min' = -0.1"}},
      {base + "frequency-min = 0.5\nfrequency-max = 0.4\n", false, {"'hydrodynamics.frequency-max' = 0.4", "(0.5, 100]"}},
      {base + "irregular-frequencies = keep\nfrequency-max = 2.5\n", true,
       {"'hydrodynamics.frequency-max' = 2.5 rad/s is out of range", "irregular frequency", "2.17"}},
      {base + "panel-size = 1\nfrequency-max = 7.1\n", false,
       {"'hydrodynamics.frequency-max' = 7.1 rad/s is out of range", "(0.02, 7.022]", "5 waterline panels"}},
      {base + "irregular-frequencies = yes\n", false,
       {"hydrodynamics.irregular-frequencies", "'yes' is not one of remove, keep"}},
      {cylinderText(kCylinderMass) + "[hydrodynamics]\nirregular-frequencies = keep\n", false,
       {"'hydrodynamics.irregular-frequencies'", "belongs to 'hydrodynamics.model' = bem"}},
      {cylinderText(kCylinderMass) + "[hydrodynamics]\npanel-size = 1\n", false,
       {"'hydrodynamics.panel-size'", "belongs to 'hydrodynamics.model' = bem, but the model is strip-theory"}},
      // another model's keys the other way round (issue 28 item 15): strip theory's and WAMIT's under bem
      {base + "added-mass-coefficient = 1.2\n", false,
       {"'hydrodynamics.added-mass-coefficient'", "belongs to 'hydrodynamics.model' = strip-theory, but the model is bem"}},
      {base + "wamit-ulen = 2\n", false,
       {"'hydrodynamics.wamit-ulen'", "belongs to 'hydrodynamics.model' = wamit, but the model is bem"}},
  };
  for (const Case& c : cases) {
    const std::string e = err(c.text, c.prepare);
    for (const std::string& name : c.names) EXPECT_NE(e.find(name), std::string::npos) << name << " in: " << e;
  }
}

// Bodies of revolution in either direction: a frustum narrowing upwards through the water line (the
// OC3 taper's shape) and one widening upwards (an ice cone), against V = pi h (R^2 + R r + r^2) / 3.
TEST(Floater, FrustumsInEitherDirectionGiveTheAnalyticVolumeAndWaterplane) {
  const fs::path d = scratch("frustum");
  struct Case {
    double zKeel, rKeel, zTop, rTop;
  };
  for (const Case c : {Case{-12.0, 4.7, 4.0, 3.25}, Case{-6.0, 3.0, 3.0, 6.0}}) {
    const double rWater = c.rKeel + (c.rTop - c.rKeel) * (0.0 - c.zKeel) / (c.zTop - c.zKeel);
    const double volume = M_PI * (-c.zKeel) * (c.rKeel * c.rKeel + c.rKeel * rWater + rWater * rWater) / 3.0;
    std::ostringstream s;
    s.precision(17);
    s << "[floater]\n[environment]\ngravity = 9.81\n[mass]\nmass = " << 1025.0 * volume
      << "\ncentre-of-gravity = 0 0 -8\ninertia = 1e7 1e7 1e6\n[geometry]\nprofile = " << c.zKeel << " " << c.rKeel
      << ", " << c.zTop << " " << c.rTop << "\n";
    const FloaterModel m = prepareFloater(readFloaterFile(writeFile(d / "f.ini", s.str())));
    EXPECT_NEAR(m.displacement.volume, volume, 0.005 * volume) << "keel r " << c.rKeel << ", top r " << c.rTop;
    EXPECT_NEAR(m.displacement.waterplaneArea, M_PI * rWater * rWater, 0.005 * M_PI * rWater * rWater);
    EXPECT_TRUE(m.warnings.empty());
  }
}

TEST(Floater, BuoyancyCheckTripsWithBothValuesOrWarns) {
  const fs::path d = scratch("buoyancy");
  // 3 % too heavy: the run must not start
  const fs::path heavy = writeFile(d / "heavy.ini", cylinderText(1.03 * kCylinderMass));
  const std::string e = errorOf([&] { prepareFloater(readFloaterFile(heavy)); });
  EXPECT_NE(e.find("weight plus mooring vertical load"), std::string::npos) << e;
  EXPECT_NE(e.find("buoyancy"), std::string::npos) << e;
  EXPECT_NE(e.find("1.57947e+07"), std::string::npos) << "buoyancy rho g V: " << e;
  EXPECT_NE(e.find("1.62686e+07"), std::string::npos) << "the weight, 1.03 x: " << e;
  // within the tolerance, or turned into a warning
  EXPECT_NO_THROW(prepareFloater(readFloaterFile(writeFile(d / "ok.ini", cylinderText(1.005 * kCylinderMass)))));
  const FloaterModel m = prepareFloater(readFloaterFile(
      writeFile(d / "warn.ini", cylinderText(1.03 * kCylinderMass) + "[checks]\nbuoyancy = warning\n")));
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("differ by -2.91"), std::string::npos) << m.warnings[0];
}

TEST(Floater, DisplacementCheckTripsWhenWamitAndProfileDisagree) {
  const fs::path d = scratch("displacement");
  std::string text = fileText(shippedFloaterDirectory() / "oc3_hywind" / "oc3_hywind.ini");
  // the published file passes; with the taper left out (a 9.4-m cylinder to the top) it must not
  EXPECT_NO_THROW(prepareFloater(readFloaterFile(shippedFloaterDirectory() / "oc3_hywind" / "oc3_hywind.ini")));
  const std::string from = "profile = -120 4.7, -12 4.7, -4 3.25, 10 3.25";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "profile = -120 4.7, 10 4.7");
  const std::string wamit = "wamit = Spar";
  text.replace(text.find(wamit), wamit.size(), "wamit = " + (shippedFloaterDirectory() / "oc3_hywind" / "Spar").string());
  text += "";
  const fs::path f = writeFile(d / "no_taper.ini", text);
  const std::string e = errorOf([&] { prepareFloater(readFloaterFile(f)); });
  EXPECT_NE(e.find("C33 (waterplane area)"), std::string::npos) << e;
  EXPECT_NE(e.find("WAMIT 332941"), std::string::npos) << e;
  EXPECT_NE(e.find("profile 697574"), std::string::npos) << "rho g pi 4.7^2: " << e;
}

TEST(Floater, ParserRefusesDamagedFilesNamingKeyAndLine) {
  const fs::path d = scratch("parser");
  auto err = [&](const std::string& text) {
    return errorOf([&] { readFloaterFile(writeFile(d / "bad.ini", text)); });
  };
  const std::string ok = cylinderText(kCylinderMass);
  EXPECT_NO_THROW(readFloaterFile(writeFile(d / "ok.ini", ok)));
  std::string e = err(ok + "[mass]\n");
  EXPECT_EQ(e, "");  // an empty repeated section is harmless
  e = err(ok + "[hydrodynamics]\ndrag-coeficient = 1\n");
  EXPECT_NE(e.find("unknown key 'hydrodynamics.drag-coeficient'"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.ini:14"), std::string::npos) << e;
  e = err(cylinderText(kCylinderMass).replace(cylinderText(kCylinderMass).find("mass = "), 7, "mass = 0x1p3 "));
  EXPECT_NE(e.find("not a finite decimal number"), std::string::npos) << e;
  e = err(ok + "[environment]\ngravity = 9.8\n");
  EXPECT_NE(e.find("given twice"), std::string::npos) << e;
  e = err(ok + "[hydrodynamics]\nmodel = panel\n");
  EXPECT_NE(e.find("'panel' is not one of strip-theory, wamit"), std::string::npos) << e;
  e = err(ok + "[damping]\nlinear = 1 2 3\n");
  EXPECT_NE(e.find("needs 6 numbers"), std::string::npos) << e;
  e = err(ok + "[mooring]\nmodel = none\nvertical-load = 1e6\n");
  EXPECT_NE(e.find("belongs to 'mooring.model' = stiffness"), std::string::npos) << e;
  e = err(ok + "[mooring]\nmodel = stiffness\nstiffness = 1 1 1 1 1 1\nvertical-load = 1e400\n");
  EXPECT_NE(e.find("out of the range"), std::string::npos) << e;
  e = errorOf([&] { readFloaterFile(d); });
  EXPECT_NE(e.find("is a directory"), std::string::npos) << e;
  e = err("[floater]\nname = x\n");
  EXPECT_NE(e.find("'mass.mass' is required"), std::string::npos) << e;
}

// OC3-Hywind from its files alone (floaters/oc3_hywind: NREL's WAMIT output, the published mass
// properties, mooring stiffness, yaw spring and damping). The reference periods come from a FAST
// eigenanalysis of the flexible system; this rigid model's differences (measured: -0.1 % surge, +0.1 %
// heave, +1.3 % roll and pitch, -0.9 % yaw) come from the rigid tower and the turbine inertias
// assembled from components (definition.md). 2 % bounds them.
TEST(Floater, Oc3HywindFromFilesHasThePublishedNaturalPeriods) {
  const fs::path file = shippedFloaterDirectory() / "oc3_hywind" / "oc3_hywind.ini";
  const FloaterModel m = prepareFloater(readFloaterFile(file));
  for (int dof = 0; dof < 6; ++dof)
    EXPECT_NEAR(m.naturalPeriods[dof], m.definition.referencePeriods[dof], 0.02 * m.definition.referencePeriods[dof])
        << dofName(dof);
  // the time-domain free decay (radiation memory, extra damping, Morison drag) has the linear model's periods
  for (int dof : {2, 4}) {
    FreeDecaySetup s;
    s.floaterFile = file.string();
    s.dof = dof;
    s.offset = 2.0;
    s.mooring = SparMooring::Catenary;
    const FreeDecayResult r = runFreeDecay(s);
    ASSERT_TRUE(r.estimate.valid()) << dofName(dof);
    EXPECT_NEAR(r.estimate.period, m.naturalPeriods[dof], 0.01 * m.naturalPeriods[dof]) << dofName(dof);
    EXPECT_NEAR(r.estimate.period, r.paperPeriod, 0.02 * r.paperPeriod) << dofName(dof);
    EXPECT_GT(r.estimate.dampingRatio, 0.01) << dofName(dof) << ": radiation and the added damping decay it";
  }
}

// free-dofs = single locks every other DOF, so the DOF oscillates alone: free-decay predicts that
// period, 2 pi sqrt((M_ii + A_ii(w)) / K_ii), and runs 8 of them by default. OC3-Hywind's pitch alone
// (about the still-water reference point, surge locked) is far from its coupled surge-pitch mode: 53.15 s
// against 29.6 s. The measured period is the predicted one within 0.5 % (measured: +0.017 %), and no
// published (coupled) period is set beside it.
TEST(Floater, SingleDofFreeDecayPredictsTheDofsOwnPeriod) {
  const fs::path file = shippedFloaterDirectory() / "oc3_hywind" / "oc3_hywind.ini";
  const FloaterModel m = prepareFloater(readFloaterFile(file));
  const hydro::Matrix6d mass = m.definition.mass.rigidBodyMatrix();
  const double k55 = m.staticRestoring()[4];
  // the fixed point by hand, from A_inf: A55(w) moves the period by well under 1 % on this hull
  const double fromInfinite = 2 * M_PI * std::sqrt((mass(4, 4) + m.addedMassInfinite(4, 4)) / k55);
  EXPECT_NEAR(m.singleDofPeriods[4], fromInfinite, 0.01 * fromInfinite);
  EXPECT_GT(std::abs(m.singleDofPeriods[4] / m.naturalPeriods[4] - 1), 0.2) << "pitch alone is not the coupled mode";
  const fs::path d = scratch("single_dof");
  const auto r = icebond::testing::runCli("run free-decay --out " + (d / "pitch").string() + " -q --set floater=" +
                                          file.string() + " dof=pitch free-dofs=single offset=2");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto kv = readKeyValues(d / "pitch" / "summary.ini");
  const double predicted = std::stod(kv.at("predicted_period_s")), measured = std::stod(kv.at("period_s"));
  EXPECT_NEAR(predicted, m.singleDofPeriods[4], 1e-9 * predicted);
  EXPECT_NEAR(measured, predicted, 0.005 * predicted);
  EXPECT_NEAR(std::stod(kv.at("duration_s")), 8 * predicted, 1e-6 * predicted) << "8 of its own periods";
  EXPECT_EQ(kv.count("paper_period_s"), 0u);
}

// `floater hydro FILE --out DIR` (issue 28 item 14) writes A(w) and B(w) in every DOF pair the model has,
// not only A33(inf): OC3-Hywind's WAMIT coefficients, read back from DIR/hydrodynamics.1 as any WAMIT file,
// are the model's in every pair and frequency to the file's 10 significant digits; the printed summary
// names every DOF's A_ii, A55 among them.
TEST(Floater, HydroCommandWritesEveryPairAndFrequency) {
  const fs::path file = shippedFloaterDirectory() / "oc3_hywind" / "oc3_hywind.ini";
  const FloaterModel m = prepareFloater(readFloaterFile(file));
  ASSERT_TRUE(m.wamit);
  const fs::path d = scratch("hydro");
  const auto r = icebond::testing::runCli("floater hydro " + file.string() + " --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("A55 "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("B55"), std::string::npos) << r.output;
  hydro::WamitScaling sc;
  sc.density = m.definition.water.density;
  sc.gravity = m.definition.water.gravity;
  const hydro::WamitRadiation back = hydro::readWamitRadiation(d / "hydrodynamics.1", sc);
  ASSERT_EQ(back.frequencies.size(), m.wamit->frequencies.size());
  int pairs = 0;
  for (std::size_t f = 0; f < back.frequencies.size(); ++f) {
    EXPECT_NEAR(back.frequencies[f], m.wamit->frequencies[f], 1e-9 * m.wamit->frequencies[f]);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double aScale = std::abs(m.wamit->addedMass[f](i, i)) + std::abs(m.wamit->addedMass[f](j, j));
        const double bScale = std::abs(m.wamit->damping[f](i, i)) + std::abs(m.wamit->damping[f](j, j));
        EXPECT_NEAR(back.addedMass[f](i, j), m.wamit->addedMass[f](i, j), 1e-9 * aScale + 1e-12) << i << j << " at " << f;
        EXPECT_NEAR(back.damping[f](i, j), m.wamit->damping[f](i, j), 1e-9 * bScale + 1e-12) << i << j << " at " << f;
        pairs += f == 0 && m.wamit->addedMass[f](i, j) != 0.0;
      }
  }
  EXPECT_GE(pairs, 9) << "the coupled surge-pitch and sway-roll pairs as well as the diagonal";
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(back.addedMassInfinite(i, i), m.addedMassInfinite(i, i), 1e-9 * std::abs(m.addedMassInfinite(i, i)) + 1e-12);
  EXPECT_TRUE(fs::exists(d / "hydrodynamics.csv"));
}

TEST(Floater, CliRefusesDesignKeysWithAFloaterFile) {
  const fs::path d = scratch("cli");
  auto r = icebond::testing::runCli("run free-decay --out " + (d / "a").string() + " --set draft=150");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'draft' belongs to the built-in design"), std::string::npos) << r.output;
  r = icebond::testing::runCli("floater check arctic-spar");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("checks passed"), std::string::npos) << r.output;
}

namespace {
// A closed, outward-oriented faceted vertical cylinder (n sides, radius to the vertices r) from zb to zt,
// as OBJ text.
std::string cylinderObj(int n, double r, double zb, double zt) {
  std::ostringstream s;
  s.precision(17);
  for (int k = 0; k < n; ++k)
    s << "v " << r * std::cos(2 * M_PI * k / n) << " " << r * std::sin(2 * M_PI * k / n) << " " << zb << "\n";
  for (int k = 0; k < n; ++k)
    s << "v " << r * std::cos(2 * M_PI * k / n) << " " << r * std::sin(2 * M_PI * k / n) << " " << zt << "\n";
  for (int k = 0; k < n; ++k) {
    const int a = k + 1, b = (k + 1) % n + 1;  // bottom ring a, b; top ring a + n, b + n
    s << "f " << a << " " << b << " " << b + n << " " << a + n << "\n";
  }
  s << "f";
  for (int k = n; k >= 1; --k) s << " " << k;  // bottom, seen from below: clockwise from above
  s << "\nf";
  for (int k = 1; k <= n; ++k) s << " " << k + n;
  s << "\n";
  return s.str();
}

std::string meshFloaterText(const std::string& mesh, double mass, const std::string& wamitRoot) {
  std::ostringstream s;
  s.precision(17);
  s << "[floater]\nname = mesh spar\n[mass]\nmass = " << mass << "\ncentre-of-gravity = 0 0 -70\n"
    << "inertia = 1e10 1e10 2e8\n[geometry]\nmesh = " << mesh << "\n[hydrodynamics]\nmodel = wamit\nwamit = " << wamitRoot
    << "\n[checks]\ndisplacement = warning\n";
  return s.str();
}
}  // namespace

// A triangle-mesh hull (OBJ, and the same as binary STL): the volume and waterplane of a faceted
// cylinder against the polygon's analytic values (and within 0.5 % of the circle's), a box's exactly.
TEST(Floater, MeshHullGivesTheAnalyticVolumeAndWaterplane) {
  const fs::path d = scratch("mesh");
  const int n = 64;
  const double r = 3.25, draft = 120.0;
  writeFile(d / "spar.obj", cylinderObj(n, r, -draft, 10.0));
  const double polygon = 0.5 * n * r * r * std::sin(2 * M_PI / n);  // area of the n-gon
  const std::string root = (shippedFloaterDirectory() / "oc3_hywind" / "Spar").string();
  const FloaterModel m = prepareFloater(readFloaterFile(
      writeFile(d / "mesh.ini", meshFloaterText("spar.obj", 1025.0 * polygon * draft, root))));
  EXPECT_NEAR(m.displacement.volume, polygon * draft, 1e-9 * polygon * draft);
  EXPECT_NEAR(m.displacement.waterplaneArea, polygon, 1e-9 * polygon);
  EXPECT_NEAR(m.displacement.volume, M_PI * r * r * draft, 0.005 * M_PI * r * r * draft);
  EXPECT_NEAR(m.displacement.waterplaneArea, M_PI * r * r, 0.005 * M_PI * r * r);
  EXPECT_NEAR(m.displacement.centroidZ, -0.5 * draft, 1e-9 * draft);
  // the waterplane is the same as OC3's (6.5 m diameter): C33 agrees; the lower part does not (a warning)
  EXPECT_NEAR(m.hydrostaticStiffness(2, 2), 332941.0, 0.005 * 332941.0);
  EXPECT_FALSE(m.warnings.empty());
  // binary STL of the same triangles reads to the same hydrostatics
  const hydro::TriangleMesh obj = hydro::readTriangleMesh(d / "spar.obj");
  {
    std::ofstream stl(d / "spar.stl", std::ios::binary);
    char header[80] = {};
    stl.write(header, 80);
    const std::uint32_t count = std::uint32_t(obj.triangles.size());
    stl.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : obj.triangles) {
      float f[12] = {};
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = float(obj.vertices[t[k]](c));
      stl.write(reinterpret_cast<const char*>(f), sizeof(f));
      const std::uint16_t attr = 0;
      stl.write(reinterpret_cast<const char*>(&attr), 2);
    }
  }
  const hydro::MeshHydrostatics hs = hydro::meshHydrostatics(hydro::readTriangleMesh(d / "spar.stl"));
  EXPECT_NEAR(hs.volume, polygon * draft, 1e-6 * polygon * draft);  // float vertices
  // a box 8 x 6 m, 10 m draft, off the axis: exact, with the off-axis waterplane moments
  const hydro::TriangleMesh box = hydro::readTriangleMesh(writeFile(d / "box.obj",
      "v 1 -3 -10\nv 9 -3 -10\nv 9 3 -10\nv 1 3 -10\nv 1 -3 2\nv 9 -3 2\nv 9 3 2\nv 1 3 2\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"));
  hydro::checkClosedMesh(box, "box");
  EXPECT_TRUE(hydro::isConvexMesh(box));
  const hydro::MeshHydrostatics hb = hydro::meshHydrostatics(box);
  EXPECT_NEAR(hb.volume, 480.0, 1e-9);
  EXPECT_NEAR(hb.waterplaneArea, 48.0, 1e-12);
  EXPECT_NEAR(hb.centreOfBuoyancy.x(), 5.0, 1e-12);
  EXPECT_NEAR(hb.centreOfBuoyancy.z(), -5.0, 1e-12);
  EXPECT_NEAR(hb.waterplaneFirstMoment.x(), 48.0 * 5.0, 1e-9);
  EXPECT_NEAR(hb.waterplaneXX, 6.0 * (9.0 * 9.0 * 9.0 - 1.0) / 3.0, 1e-9);  // int_1^9 x^2 dx * 6
  // an index beyond int (found by the sanitized fuzzing: it overflowed the conversion) is refused by name
  const std::string e = errorOf([&] {
    hydro::readTriangleMesh(writeFile(d / "huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -2147483649\n"));
  });
  EXPECT_NE(e.find("huge.obj:4: vertex index -2147483649 does not exist"), std::string::npos) << e;
}

TEST(Floater, MeshHullMustBeClosedConvexAndWithWamit) {
  const fs::path d = scratch("mesh_bad");
  const std::string root = (shippedFloaterDirectory() / "oc3_hywind" / "Spar").string();
  // one side face missing: not closed
  std::string open = cylinderObj(16, 3.0, -50.0, 5.0);
  open.erase(open.find("f 1 2 18 17\n"), std::string("f 1 2 18 17\n").size());
  writeFile(d / "open.obj", open);
  std::string e = errorOf([&] { readFloaterFile(writeFile(d / "a.ini", meshFloaterText("open.obj", 1e6, root))); });
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
  // a box with a notch: not convex
  writeFile(d / "notch.obj",
            "v 0 0 -10\nv 4 0 -10\nv 2 1 -10\nv 4 4 -10\nv 0 4 -10\nv 0 0 2\nv 4 0 2\nv 2 1 2\nv 4 4 2\nv 0 4 2\n"
            "f 1 5 4 3 2\nf 6 7 8 9 10\nf 1 2 7 6\nf 2 3 8 7\nf 3 4 9 8\nf 4 5 10 9\nf 5 1 6 10\n");
  e = errorOf([&] { readFloaterFile(writeFile(d / "b.ini", meshFloaterText("notch.obj", 1e6, root))); });
  EXPECT_NE(e.find("is not convex"), std::string::npos) << e;
  // strip theory needs a profile
  writeFile(d / "c.obj", cylinderObj(16, 3.0, -50.0, 5.0));
  std::string text = meshFloaterText("c.obj", 1e6, root);
  text.replace(text.find("model = wamit"), 13, "model = strip-theory");
  text.erase(text.find("wamit = "), text.find("\n", text.find("wamit = ")) - text.find("wamit = ") + 1);  // (a wamit key is refused)
  e = errorOf([&] { readFloaterFile(writeFile(d / "c.ini", text)); });
  EXPECT_NE(e.find("needs 'hydrodynamics.model' = wamit"), std::string::npos) << e;
}

// `floater check` of a floater whose centre of gravity is above its metacentre (the shipped Arctic Spar with its
// CG raised to 40 m above the waterline): it names the unstable DOF with C55 + K55 - m g z_G and GM, and exits 1
// (it had printed "checks passed" and a pitch period of "inf"). GM of the shipped spar: C55 / (rho g V) - z_G
// (Newman 1977, "Marine Hydrodynamics", section 6.16), the same number the report prints.
TEST(Floater, CheckRefusesAStaticallyUnstableFloater) {
  const fs::path d = scratch("unstable");
  FloaterDefinition f = readFloaterFile(arcticSparFloaterFile());
  const FloaterModel shipped = prepareFloater(f);
  const double buoyancy = f.water.density * f.water.gravity * shipped.displacement.volume;
  const double gm = shipped.hydrostaticStiffness(4, 4) / buoyancy - f.mass.mass * f.water.gravity *
                                                                         f.mass.centreOfGravity.z() / buoyancy;
  EXPECT_GT(gm, 0.0);
  EXPECT_NEAR((shipped.staticRestoring()[4] - shipped.mooringStiffness(4, 4)) / buoyancy, gm, 1e-9 * gm);
  EXPECT_TRUE(shipped.staticInstabilities().empty());
  f.mass.centreOfGravity.z() = 40.0;
  const fs::path file = d / "top_heavy.ini";
  writeFloaterFile(f, file, "the shipped Arctic Spar with its centre of gravity 40 m above the waterline (test copy)");
  const auto r = icebond::testing::runCli("floater check " + file.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("pitch: C55 + K55 - m g z_G = -"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("roll: C44 + K44 - m g z_G = -"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("GM = -"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("checks passed"), std::string::npos) << r.output;
  EXPECT_EQ(icebond::testing::runCli("floater --help").code, 0);
  // and the scenes refuse it up front: free-decay wrote a period and a damping ratio of such a floater's NaN
  // run and exited 0; now no summary claims anything
  const auto decay = icebond::testing::runCli("run free-decay -q --set floater=" + file.string() +
                                              " dof=pitch offset=2 duration=100 --out " + (d / "decay").string());
  EXPECT_EQ(decay.code, 2) << decay.output;
  EXPECT_NE(decay.output.find("statically unstable: roll"), std::string::npos) << decay.output;
  EXPECT_FALSE(fs::exists(d / "decay" / "summary.ini"));
}
