// Axisymmetric radiation BEM (hydro/axisymmetric_radiation.h) against published and independent references:
//   - floating hemisphere, surge: Hulme (1982) Table 2 (two transcriptions); heave: Hulme (1982) Table 1 and his
//   eq. (3.18); heave and surge limits: exact image solutions;
//   - truncated vertical cylinder, finite depth: two eigenfunction-matching programs (program output, not a
//   publication); radius 1 m, draft 0.5 m, surge, deep water and h = 1 m: the published BEM table of Liu
//   (2019), J. Mar. Sci. Eng. 7(3), 81, Tables 1 and 2 (WAMIT column);
//   - OC3-Hywind spar: NREL's WAMIT file tests/data/oc3_hywind/Spar.1 (Jonkman 2010, provenance in its
//   README);
//   - the lid that removes the irregular frequencies (the default): OC3 over the whole WAMIT file (0.05-5 rad/s),
//   surge damping of a deep cylinder and of OC3 against MacCamy & Fuchs (1954) with the Haskind relation (exact
//   for a vertical cylinder), the hemisphere near its irregular frequencies, unchanged results below them;
//   - reciprocity, B >= 0, the WAMIT .1 round trip, bad input;
//   - Arctic Spar heave free decay with the computed kernel vs the damping ratio predicted from B33(omega_n).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "hydro/axisymmetric_radiation.h"
#include "hydro/decay_analysis.h"
#include "hydro/hull_profile.h"
#include "hydro/radiation_memory.h"
#include "hydro/wamit_reader.h"
#include "common/validation.h"

using namespace icebond::hydro;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

// unit hemisphere meridian as a polygon of n segments (waterline to the axis)
std::vector<MeridianPoint> hemisphere(int n) {
  std::vector<MeridianPoint> m;
  for (int i = 0; i <= n; ++i) {
    const double t = 0.5 * kPi * i / n;
    m.push_back({i == n ? 0.0 : std::cos(t), i == 0 ? 0.0 : -std::sin(t)});
  }
  return m;
}

// rho = g = a = 1: nu a = omega^2, coefficients over rho V = 2 pi / 3 (and B also over omega), as Hulme
// tabulates
struct Hemisphere {
  AxisymmetricRadiationSolver solver;
  explicit Hemisphere(bool lid)
      : solver(hemisphere(64), [lid] {
          AxisymmetricRadiationOptions o;
          o.waterDensity = 1.0;
          o.gravity = 1.0;
          o.panelSize = 0.05;
          o.waterlinePanelSize = 0.02;
          o.removeIrregularFrequencies = lid;
          return o;
        }()) {}
};

// with the lid (the default), and without it (the irregular frequencies kept)
const Hemisphere& unitHemisphere() {
  static const Hemisphere h(true);
  return h;
}
const Hemisphere& unitHemisphereWithoutLid() {
  static const Hemisphere h(false);
  return h;
}

// Hulme (1982), J. Fluid Mech. 121, 443-463, Table 1 (heave: A33 / (rho 2/3 pi a^3), B33 / (rho 2/3 pi a^3
// omega)) and Table 2 (surge, the same for A11, B11) at the 24 values of K a = omega^2 a / g from 0.1 to 10 that
// both tables list. Read from a second transcription of both tables, tests/data/hulme1982_full.txt of the public
// repository winsccssvly/HydroBEM (commit ec347ec7), whose script scripts/extract_hulme.py says it parsed them from
// a Markdown conversion of the paper, each row checked against the PDF; the paper itself was not available here.
// Four decimals, as printed.
struct HulmeRow {
  double ka, a33, b33, a11, b11;
};
constexpr HulmeRow kHulme[] = {
    {0.1, 0.8627, 0.1816, 0.5223, 0.0011}, {0.2, 0.7938, 0.2793, 0.5515, 0.0082},
    {0.3, 0.7157, 0.3254, 0.5848, 0.0255}, {0.4, 0.6452, 0.3410, 0.6175, 0.0557},
    {0.5, 0.5861, 0.3391, 0.6439, 0.0987}, {0.6, 0.5381, 0.3271, 0.6586, 0.1516},
    {0.7, 0.4999, 0.3098, 0.6582, 0.2092}, {0.8, 0.4698, 0.2899, 0.6421, 0.2653},
    {0.9, 0.4464, 0.2691, 0.6127, 0.3145}, {1.0, 0.4284, 0.2484, 0.5740, 0.3535},
    {1.2, 0.4047, 0.2096, 0.4860, 0.3978}, {1.4, 0.3924, 0.1756, 0.4038, 0.4061},
    {1.6, 0.3871, 0.1469, 0.3371, 0.3929}, {1.8, 0.3864, 0.1229, 0.2865, 0.3695},
    {2.0, 0.3884, 0.1031, 0.2493, 0.3424}, {2.5, 0.3988, 0.0674, 0.1951, 0.2769},
    {3.0, 0.4111, 0.0452, 0.1720, 0.2237}, {4.0, 0.4322, 0.0219, 0.1620, 0.1511},
    {5.0, 0.4471, 0.0116, 0.1679, 0.1073}, {6.0, 0.4574, 0.0066, 0.1772, 0.0794},
    {7.0, 0.4647, 0.0040, 0.1865, 0.0608}, {8.0, 0.4700, 0.0026, 0.1949, 0.0479},
    {9.0, 0.4740, 0.0017, 0.2022, 0.0386}, {10.0, 0.4771, 0.0012, 0.2085, 0.0317}};

std::vector<double> hulmeFrequencies() {
  std::vector<double> w;
  for (const HulmeRow& r : kHulme) w.push_back(std::sqrt(r.ka));
  return w;
}
// the unit hemisphere at the 24 K a of kHulme (rho = g = a = 1, so omega = sqrt(K a)), solved once
const RadiationCoefficients& hulmeTableSolve() {
  static const RadiationCoefficients c = unitHemisphere().solver.solve(hulmeFrequencies());
  return c;
}
const RadiationCoefficients& hulmeTableSolveWithoutLid() {
  static const RadiationCoefficients c = unitHemisphereWithoutLid().solver.solve(hulmeFrequencies());
  return c;
}

// A_dd and B_dd of the 24-row solve against the table's columns (a, b), 2 % each; B only where the table
// prints at least 0.0100 (below, its four-decimal rounding alone exceeds 0.6 %). Returns the B rows compared.
int compareWithHulme(int dof, double HulmeRow::*a, double HulmeRow::*b) {
  const RadiationCoefficients& c = hulmeTableSolve();
  const double m0 = 2.0 * kPi / 3.0;
  int dampingRows = 0;
  for (std::size_t i = 0; i < c.frequencies.size(); ++i) {
    const HulmeRow& r = kHulme[i];
    EXPECT_NEAR(c.frequencies[i], std::sqrt(r.ka), 1e-12);
    EXPECT_NEAR(c.addedMass[i](dof, dof) / m0, r.*a, 0.02 * r.*a) << "Ka = " << r.ka;
    if (r.*b < 0.01) continue;
    ++dampingRows;
    EXPECT_NEAR(c.damping[i](dof, dof) / (m0 * c.frequencies[i]), r.*b, 0.02 * r.*b) << "Ka = " << r.ka;
  }
  return dampingRows;
}

// truncated vertical cylinder, radius a = 1, draft d = 1 (waterline, side, flat bottom to the axis); rho = g = 1.
// Panels 0.025 a (waterline and the bottom edge 0.01 a): 85 panels. At 0.05 a (45 panels) the largest difference from
// both references below is 1.0 % (A55) and 0.76 % (B33 at K a = 1.5), at 0.025 a 0.45 % and 0.31 %: first order in
// the panel size, as the sharp bottom edge makes it.
RadiationCoefficients truncatedCylinder(double depth, const std::vector<double>& ka) {
  const std::vector<MeridianPoint> cyl{{1.0, 0.0}, {1.0, -1.0}, {0.0, -1.0}};
  AxisymmetricRadiationOptions o;
  o.waterDensity = 1.0;
  o.gravity = 1.0;
  o.waterDepth = depth;
  o.panelSize = 0.025;
  o.waterlinePanelSize = 0.01;
  std::vector<double> w;
  for (double k : ka) w.push_back(std::sqrt(k));
  return AxisymmetricRadiationSolver(cyl, o).solve(w);
}

// OC3-Hywind hull below the waterline (Jonkman 2010, NREL/TP-500-47535, table 2-1;
// floaters/oc3_hywind/definition.md): 6.5 m diameter to z = -4 m, taper to 9.4 m at z = -12 m, 9.4 m to the
// keel at z = -120 m; depth 320 m
std::vector<MeridianPoint> oc3Meridian() {
  return {{3.25, 0.0}, {3.25, -4.0}, {4.7, -12.0}, {4.7, -120.0}, {0.0, -120.0}};
}

// OC3 at the file's 100 frequencies, 0.05-5 rad/s: panels 1 m, 0.125 m at the waterline (141 panels; 9 on the lid).
// The waterline panel sets the accuracy at the top of the range: B11 at 5 rad/s (7.7 waterline panels to a
// wavelength) is +2.2 % from MacCamy-Fuchs with 0.125 m, +7.9 % with 0.25 m (docs/hydro.md).
AxisymmetricRadiationOptions oc3Options(bool lid) {
  AxisymmetricRadiationOptions o;
  o.waterDepth = 320.0;
  o.panelSize = 1.0;
  o.waterlinePanelSize = 0.125;
  o.removeIrregularFrequencies = lid;
  return o;
}

struct Oc3 {
  WamitRadiation wamit;
  RadiationCoefficients bem;
  std::size_t panels = 0, lidPanels = 0;
  explicit Oc3(bool lid) {
    wamit = readWamitRadiation(fs::path(ICEBOND_TEST_DATA_DIR) / "oc3_hywind" /
                               "Spar.1");  // rho 1025, g 9.80665, ULEN 1
    AxisymmetricRadiationSolver s(oc3Meridian(), oc3Options(lid));
    panels = s.panelCount();
    lidPanels = s.lidPanelCount();
    bem = s.solve(wamit.frequencies);
  }
};

// with the lid (the default) and without
const Oc3& oc3() {
  static const Oc3 o(true);
  return o;
}
const Oc3& oc3WithoutLid() {
  static const Oc3 o(false);
  return o;
}

// Surge damping of a bottom-mounted vertical cylinder of radius a in deep water: the exciting force of MacCamy &
// Fuchs (1954, "Wave forces on piles: a diffraction theory", Beach Erosion Board Tech. Memo. 69),
// |X1| = 4 rho g / (k^2 |H1'(k a)|) per unit wave amplitude (tanh k h = 1), through the Haskind relation of
// Newman (1962, J. Ship Res. 6), B11 = k / (8 pi rho g c_g) int_0^2pi |X1 cos b|^2 db with c_g = g / (2 omega):
// B11 = 4 rho omega / (k^3 |H1'(k a)|^2), H1' = J1' + i Y1', J1' = J0 - J1 / x, Y1' = Y0 - Y1 / x. A truncated
// cylinder of draft T has the same to O(e^{-2 k T}).
double macCamyFuchsSurgeDamping(double rho, double g, double a, double omega) {
  const double k = omega * omega / g, x = k * a;
  const double dj = ::j0(x) - ::j1(x) / x, dy = ::y0(x) - ::y1(x) / x;
  return 4.0 * rho * omega / (k * k * k * (dj * dj + dy * dy));
}

// the lowest irregular frequency of the OC3 hull (mode m = 0 at the waterline radius 3.25 m, draft 120 m)
double oc3Irregular() {
  AxisymmetricRadiationOptions o;
  o.waterDepth = 320.0;
  o.panelSize = 5.0;
  return AxisymmetricRadiationSolver(oc3Meridian(), o).irregularFrequencyEstimate();
}

}  // namespace

// Hulme (1982), "The wave forces acting on a floating hemisphere undergoing forced periodic oscillations",
// J. Fluid Mech. 121, 443-463, Table 2 (surge): A11 / (rho 2/3 pi a^3) and B11 / (rho 2/3 pi a^3 omega)
// against K a = omega^2 a / g. The values were read from a transcription of Table 2 in a public repository (a
// Python list headed with the citation above; found by code search), not from the paper itself, which I could
// not open; they are printed to 4 decimals. The last entry of that transcription (0.2732) is the K a ->
// infinity limit.
TEST(HydroRadiation, HemisphereSurgeMatchesHulme1982Table2) {
  const auto& s = unitHemisphere().solver;
  const double ka[] = {0.2, 0.5, 0.8, 1.0, 1.4, 2.0, 3.0, 5.0, 10.0};
  const double aHulme[] = {0.5515, 0.6439, 0.6421, 0.5740, 0.4038, 0.2493, 0.1720, 0.1679, 0.2085};
  const double kaB[] = {0.3, 0.5, 0.8, 1.0, 1.2};
  const double bHulme[] = {0.0255, 0.0987, 0.2653, 0.3535, 0.3978};
  std::vector<double> w;
  for (double k : ka) w.push_back(std::sqrt(k));
  const RadiationCoefficients c = s.solve(w);
  const double m0 = 2.0 * kPi / 3.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(c.addedMass[i](0, 0) / m0, aHulme[i], 0.02 * aHulme[i]) << "Ka = " << ka[i];
    EXPECT_NEAR(c.addedMass[i](1, 1), c.addedMass[i](0, 0), 1e-12 * m0);  // sway by symmetry
  }
  std::vector<double> wb;
  for (double k : kaB) wb.push_back(std::sqrt(k));
  const RadiationCoefficients cb = s.solve(wb);
  for (std::size_t i = 0; i < wb.size(); ++i)
    EXPECT_NEAR(cb.damping[i](0, 0) / (m0 * wb[i]), bHulme[i], 0.02 * bHulme[i]) << "Ka = " << kaB[i];
  EXPECT_NEAR(c.addedMassInfinite(0, 0) / m0, 0.2732, 0.02 * 0.2732);
}

// Hulme (1982), Table 1 (heave), all 24 rows 0.1 <= K a <= 10 (kHulme, where the transcription is named), and the
// K a -> 0 limit L = 0.830951 of his eq. (3.18) (the row K a = 0 of Table 1 to four digits; the K a -> inf row, 1/2,
// is the image limit of HemisphereImageLimitsAreExact). Tolerance 2 % of each value, the issue's. B33 is compared where the table
// prints at least 0.0100 (K a <= 5): below that (0.0066 ... 0.0012 at K a = 6 ... 10) the four-decimal rounding
// alone is 0.8 ... 4 % of the value, so a 2 % comparison would test the rounding, not the solver; there the BEM
// differs from the printed values by at most 1.2e-4 (K a = 6), 3.4e-4 of the largest B33 (docs/hydro.md).
// Measured at 64 panels with the lid (the default): A33 within 0.02 %, B33 within 0.13 % up to K a = 3, +0.44 % and
// +0.92 % at 4 and 5 (B33 = 0.0219 and 0.0116: 1e-4 absolute, the lid's discretisation error; without the lid
// +0.08 % and +0.11 %, A33 then within 0.12 %), A33(0) +0.004 %.
TEST(HydroRadiation, HemisphereHeaveMatchesHulme1982Table1) {
  EXPECT_EQ(compareWithHulme(2, &HulmeRow::a33, &HulmeRow::b33), 19);
  EXPECT_NEAR(hulmeTableSolve().addedMassZero(2, 2) / (2.0 * kPi / 3.0), 0.830951, 0.02 * 0.830951);
}

// Hulme (1982), Table 2 (surge) in the same second transcription (kHulme): all 24 rows of A11, and B11 where the
// table prints at least 0.0100 (K a >= 0.3; the rows 0.0011 and 0.0082 are rounded by 4.5 % and 0.6 %). This
// extends the test of Table 2 above, whose transcription stops listing B11 at K a = 1.4, to K a = 10. The two
// transcriptions disagree in four entries: A11 at K a = 0.7 (0.6682 there, 0.6582 here), 1.8 (0.2866, 0.2865), 2.5
// (0.1961, 0.1951) and B11 at 1.4 (0.406, 0.4061). The BEM gives 0.6581, 0.2866, 0.1951, 0.4060: the first
// transcription's 0.6682 and 0.1961 are a digit off (its 0.6682 would also be a spike between 0.6586 and 0.6421),
// the other two are the last digit. Tolerance 2 %. Measured at 64 panels with the lid: A11 within 0.21 % (K a = 4),
// B11 within 0.15 % up to K a = 5, then rising to +1.1 % at K a = 10 (the lid's discretisation error, 12 panels to a
// wavelength: +0.17 % at 128 panels). Without the lid the irregular frequencies of the m = 1 interior problem gave
// K a = 4: A11 +0.70 %; K a = 7: A11 -1.13 %, B11 -0.84 % (HemisphereLidRemovesTheIrregularFrequencySpikes).
TEST(HydroRadiation, HemisphereSurgeMatchesSecondTranscriptionOfHulme1982Table2) {
  const RadiationCoefficients& c = hulmeTableSolve();
  const double m0 = 2.0 * kPi / 3.0;
  EXPECT_EQ(compareWithHulme(0, &HulmeRow::a11, &HulmeRow::b11), 22);
  // the two entries where the transcriptions differ by more than the last digit: this one is right
  EXPECT_NEAR(c.addedMass[6](0, 0) / m0, 0.6582, 0.002 * 0.6582);   // K a = 0.7 (not 0.6682)
  EXPECT_NEAR(c.addedMass[15](0, 0) / m0, 0.1951, 0.002 * 0.1951);  // K a = 2.5 (not 0.1961)
}

// The hemisphere's deviations from Hulme's Table 2 near the irregular frequencies of the solver without the lid
// (the m = 1 interior eigenvalues near K a = 4 and 7) are spikes: the deviation at K a = 4 and 7 less the mean of its
// two neighbours' (3 and 5, 6 and 8). Without the lid they are A11 +0.71 % and -1.13 %, B11 -0.92 % at 7 (64 panels);
// with the lid they fall below 0.1 % (measured A11 +0.05 %, 0.00 %; B11 -0.01 %, +0.02 %). What the lid leaves is its
// own smooth discretisation error, B11 rising to +1.1 % at K a = 10 (+0.17 % at 128 panels; docs/hydro.md).
TEST(HydroRadiation, HemisphereLidRemovesTheIrregularFrequencySpikes) {
  const double m0 = 2.0 * kPi / 3.0;
  auto deviation = [&](const RadiationCoefficients& c, std::size_t row, bool damping) {
    const HulmeRow& r = kHulme[row];
    return damping ? c.damping[row](0, 0) / (m0 * c.frequencies[row]) / r.b11 - 1.0 : c.addedMass[row](0, 0) / m0 / r.a11 - 1.0;
  };
  auto spike = [&](const RadiationCoefficients& c, std::size_t row, bool damping) {
    return deviation(c, row, damping) - 0.5 * (deviation(c, row - 1, damping) + deviation(c, row + 1, damping));
  };
  const std::size_t ka4 = 17, ka7 = 20;
  ASSERT_EQ(kHulme[ka4].ka, 4.0);
  ASSERT_EQ(kHulme[ka7].ka, 7.0);
  const RadiationCoefficients& lid = hulmeTableSolve();
  const RadiationCoefficients& none = hulmeTableSolveWithoutLid();
  EXPECT_GT(std::abs(spike(none, ka4, false)), 0.004);
  EXPECT_GT(std::abs(spike(none, ka7, false)), 0.004);
  EXPECT_GT(std::abs(spike(none, ka7, true)), 0.004);
  for (std::size_t row : {ka4, ka7})
    for (bool damping : {false, true}) {
      EXPECT_LT(std::abs(spike(lid, row, damping)), 0.001) << "K a " << kHulme[row].ka << (damping ? " B11" : " A11");
      EXPECT_LT(std::abs(deviation(lid, row, damping)), 0.006) << "K a " << kHulme[row].ka << (damping ? " B11" : " A11");
    }
}

// Truncated vertical cylinder in finite depth, NOT a published table: no tabulated eigenfunction-matching
// values of a truncated cylinder were found (Yeung 1981, Appl. Ocean Res. 3(3), 119-133, and the later
// eigenfunction-matching papers give their cylinder results as figures, as far as the search reached;
// docs/hydro.md; the one published table found, Liu 2019, holds BEM values in surge only:
// TruncatedCylinderMatchesLiu2019Tables1And2). The reference is program output: the
// eigenfunction-matching solution (the formulation of Yeung 1981 and Garrett 1971, heave as Bhatta & Rahman 1995,
// surge as Bhatta 2003) computed by the public repository winsccssvly/HydroBEM (commit ec347ec7), file
// tests/data/cylinder_finite_depth.txt, written by its scripts/gen_cylinder_reference.py, which states its truncation
// converged and extrapolated to better than 5e-6. a = d = 1, h / a = 2 and 4, K a = omega^2 a / g = 0.4, 0.8, 1.5
// (below the first irregular frequency of the solver without the lid, K a = 2.44), A / (rho a^3) and B / (rho omega
// a^3). Tolerance 2 %. Measured (85 panels, with the lid): A33 +0.13 ... +0.17 %, B33 -0.03 ... -0.29 %, A11 +0.05 ...
// +0.08 %, B11 +0.02 ... +0.06 % (without the lid the same within 0.03 %).
TEST(HydroRadiation, TruncatedCylinderFiniteDepthMatchesEigenfunctionMatching) {
  struct Row {
    double h, ka, a33, b33, a11, b11;
  };
  const Row rows[] = {{2.0, 0.4, 1.940154076, 0.7107076064, 2.370760208, 0.5503827251},
                      {2.0, 0.8, 1.775587193, 0.3687504810, 2.144233779, 1.403494321},
                      {2.0, 1.5, 1.864562768, 0.07744079602, 0.8730149751, 1.541754199},
                      {4.0, 0.4, 1.795795693, 0.4819582811, 2.350909834, 0.3209168026},
                      {4.0, 0.8, 1.641386768, 0.2529078152, 2.295169736, 1.385449664},
                      {4.0, 1.5, 1.701092427, 0.05303661989, 0.8747950954, 1.552711742}};
  for (double h : {2.0, 4.0}) {
    const RadiationCoefficients c = truncatedCylinder(h, {0.4, 0.8, 1.5});
    for (const Row& r : rows) {
      if (r.h != h) continue;
      const std::size_t i = r.ka == 0.4 ? 0 : r.ka == 0.8 ? 1 : 2;
      const double w = c.frequencies[i];
      EXPECT_NEAR(c.addedMass[i](2, 2), r.a33, 0.02 * r.a33) << "h " << h << " Ka " << r.ka;
      EXPECT_NEAR(c.damping[i](2, 2) / w, r.b33, 0.02 * r.b33) << "h " << h << " Ka " << r.ka;
      EXPECT_NEAR(c.addedMass[i](0, 0), r.a11, 0.02 * r.a11) << "h " << h << " Ka " << r.ka;
      EXPECT_NEAR(c.damping[i](0, 0) / w, r.b11, 0.02 * r.b11) << "h " << h << " Ka " << r.ka;
    }
  }
}

// The same cylinder against a second, independent semi-analytic program, also program output and not a
// publication: pre_postprocessing_python/SecondOrder/truncated_cylinder_reference.py of the public repository
// Marine-Renewable-Energies-Lab/HAMS-MREL (eigenfunction matching after Garrett 1971 and Yeung 1981, with a
// corner-singular basis in the gap), whose values for radius 10 m, draft 10 m, depth 100 m (g = 9.80665, moments
// about the waterplane centre) are quoted in test/test_qtf_motion.f90 of that repository: at omega = 0.7 rad/s
// (commit b8d79369) A/rho = 2492.18 (11), -8852.26 (15), 1748.00 (33), 54844.27 (55) and B/(rho omega) = 544.31,
// -1706.77, 419.78, 5351.79; at 1.8 and 2.8 rad/s (commit 6ac410fa, its ref_a and ref_b, 16 digits) the entries 11,
// 15, 33, 51, 55. Scaled to a = 1: h / a = 10, K a = omega^2 10 / 9.80665 = 0.4997, 3.304 and 7.995 (the last two
// above the first irregular frequencies of this hull without the lid, K a = 2.44 for m = 0 and 3.84 for m = 1),
// A over rho a^3, a^4, a^5. Tolerance 2 %, at 1.8 and 2.8 rad/s for the entries above 1 % of the largest A (of B) at
// that frequency, scaled to a = 1 (HAMS-MREL's own criterion; it leaves out B33, 1.5e-3 and 3e-7 of B11). Measured (85
// panels, with the lid): 0.7 rad/s A11 +0.05 %, A15 +0.21 %, A33 +0.14 %, A55 +0.45 %, B11 +0.06 %, B15 +0.16 %,
// B33 -0.09 %, B55 +0.29 %; 1.8 and 2.8 rad/s within 0.55 % (A55) and 1.56 % (B55 at 2.8 rad/s; 0.54 % at 165
// panels). Without the lid the two are within 0.8 % too: neither frequency sits on an irregular frequency.
TEST(HydroRadiation, TruncatedCylinderMatchesHamsMrelSemiAnalyticReference) {
  const RadiationCoefficients c = truncatedCylinder(10.0, {0.49 * 10.0 / 9.80665});
  const double w = c.frequencies[0];
  const std::pair<int, int> pairs[] = {{0, 0}, {0, 4}, {2, 2}, {4, 4}};
  const double a[] = {2492.18 / 1e3, -8852.26 / 1e4, 1748.00 / 1e3, 54844.27 / 1e5};  // A / (rho a^k), a = 10 m
  const double b[] = {544.31 / 1e3, -1706.77 / 1e4, 419.78 / 1e3, 5351.79 / 1e5};
  for (int k = 0; k < 4; ++k) {
    const auto [i, j] = pairs[k];
    EXPECT_NEAR(c.addedMass[0](i, j), a[k], 0.02 * std::abs(a[k])) << "A" << i + 1 << j + 1;
    EXPECT_NEAR(c.damping[0](i, j) / w, b[k], 0.02 * std::abs(b[k])) << "B" << i + 1 << j + 1;
  }
  // 1.8 and 2.8 rad/s: A / rho and B / (rho omega) of the 10-m cylinder, entries 11, 15, 33, 51, 55
  const double refA[2][5] = {{4.397910074760794e+02, -2.435306257555518e+03, 1.788230232032700e+03,
                              -2.435306570088258e+03, 3.493824493134971e+04},
                             {6.904053255396620e+02, -3.477723757647814e+03, 1.822455102718240e+03,
                              -3.477724075227684e+03, 3.862359208671882e+04}};
  const double refB[2][5] = {{5.313649599917072e+02, -1.311205787299898e+03, 8.191339661078715e-01,
                              -1.311205789505384e+03, 3.235555124988715e+03},
                             {9.838944040298490e+01, -1.224452426278691e+02, 2.901765536094465e-05,
                              -1.224452426347644e+02, 1.523825868064106e+02}};
  const int ii[5] = {0, 0, 2, 4, 4}, jj[5] = {0, 4, 2, 0, 4}, power[5] = {3, 4, 3, 4, 5};
  const RadiationCoefficients hi = truncatedCylinder(10.0, {1.8 * 1.8 * 10.0 / 9.80665, 2.8 * 2.8 * 10.0 / 9.80665});
  int compared = 0;
  for (int f = 0; f < 2; ++f) {
    double largestA = 0.0, largestB = 0.0;  // of the values scaled to a = 1
    for (int k = 0; k < 5; ++k) {
      largestA = std::max(largestA, std::abs(refA[f][k]) / std::pow(10.0, power[k]));
      largestB = std::max(largestB, std::abs(refB[f][k]) / std::pow(10.0, power[k]));
    }
    for (int k = 0; k < 5; ++k) {
      const double scale = std::pow(10.0, power[k]);
      const double ra = refA[f][k] / scale, rb = refB[f][k] / scale;
      if (std::abs(ra) > 0.01 * largestA) {
        ++compared;
        EXPECT_NEAR(hi.addedMass[f](ii[k], jj[k]), ra, 0.02 * std::abs(ra)) << "A" << ii[k] + 1 << jj[k] + 1 << " f " << f;
      }
      if (std::abs(rb) > 0.01 * largestB) {
        ++compared;
        EXPECT_NEAR(hi.damping[f](ii[k], jj[k]) / hi.frequencies[f], rb, 0.02 * std::abs(rb))
            << "B" << ii[k] + 1 << jj[k] + 1 << " f " << f;
      }
    }
  }
  EXPECT_EQ(compared, 18);
}

// Truncated vertical cylinder against a PUBLISHED table: Liu (2019), "HAMS: A Frequency-Domain Preprocessor
// for Wave-Structure Interactions - Theory, Development, and Application", J. Mar. Sci. Eng. 7(3), 81,
// doi:10.3390/jmse7030081, section 4.2: radius 1.0 m, draft 0.5 m, surge A11 [kg] and B11 [kg/s] at
// omega = 0.2, 0.4, ..., 3.0 rad/s, Table 1 (deep water) and Table 2 (depth h = 1.0 m), the WAMIT column (the
// HAMS column is within 0.22 % of it). They are BEM values on one coarse mesh (a quarter body of 16 x 8 x 8
// constant panels, the waterplane 16 x 8 panels to remove the irregular frequencies), not an analytical
// solution. They were read from a text of the paper marked "for peer review" (the final PDF was not available
// here). The paper states neither rho nor g. rho = 1025 kg/m^3 (HAMS's own value): with it this BEM is
// 0.7 ... 1.2 % below every entry, with 1000 it would be 3.1 ... 3.6 % below (the second pair of checks
// below). g = 9.80665 m/s^2 (HAMS's): 9.81 moves these values by 0.1 % at most. Every row is compared,
// including B11 where it is tiny (deep water, 0.2 rad/s: 1.7e-5 kg/s, 1e-8 of its largest): the relative
// difference is -0.73 % there, so no row is left out. Tolerance 2 %. Measured (65 panels, 0.025 m, 0.01 m at
// the waterline and the bottom edge, 42 on the lid): deep A11 -1.01 ... -1.11 %, B11 -0.73 ... -1.22 %; h = 1
// A11 -0.85 ... -0.92 %, B11 -0.71 ... -0.85 %. The offsets grow slightly as the panels shrink (first order;
// extrapolated A11 -1.25 %, B11 -1.37 % deep, -1.04 % and -0.96 % at h = 1), which points to the table's
// coarse mesh rather than to this solver (within 0.08 % of eigenfunction matching in surge, above; on coarse
// meshes it is high too: +0.6 % at 12 panels; docs/hydro.md). The first irregular frequency, 5.3 rad/s, is
// above the range.
TEST(HydroRadiation, TruncatedCylinderMatchesLiu2019Tables1And2) {
  struct Row {
    double omega, a11, b11;  // [rad/s], [kg], [kg/s]
  };
  // Liu (2019) Table 1 (infinite depth), WAMIT column
  constexpr Row deep[] = {{0.2, 6.7568e2, 1.7268e-5}, {0.4, 6.7936e2, 2.2011e-3}, {0.6, 6.8579e2, 3.7344e-2},
                          {0.8, 6.9549e2, 2.7705e-1}, {1.0, 7.0922e2, 1.3046e0},  {1.2, 7.2788e2, 4.6031e0},
                          {1.4, 7.5238e2, 1.3291e1},  {1.6, 7.8334e2, 3.3080e1},  {1.8, 8.2058e2, 7.3303e1},
                          {2.0, 8.6241e2, 1.4757e2},  {2.2, 9.0476e2, 2.7317e2},  {2.4, 9.4056e2, 4.6770e2},
                          {2.6, 9.6010e2, 7.4201e2},  {2.8, 9.5338e2, 1.0906e3},  {3.0, 9.1415e2, 1.4858e3}};
  // Liu (2019) Table 2 (h = 1.0 m), WAMIT column
  constexpr Row shallow[] = {
      {0.2, 8.3854e2, 5.9721e-1}, {0.4, 8.5148e2, 4.8329e0}, {0.6, 8.6824e2, 1.6558e1},
      {0.8, 8.8693e2, 3.9913e1},  {1.0, 9.0584e2, 7.9292e1}, {1.2, 9.2323e2, 1.3918e2},
      {1.4, 9.3726e2, 2.2386e2},  {1.6, 9.4593e2, 3.3692e2}, {1.8, 9.4728e2, 4.8064e2},
      {2.0, 9.3948e2, 6.5535e2},  {2.2, 9.2108e2, 8.5877e2}, {2.4, 8.9127e2, 1.0857e3},
      {2.6, 8.5006e2, 1.3283e3},  {2.8, 7.9838e2, 1.5761e3}, {3.0, 7.3801e2, 1.8180e3}};
  constexpr double rho = 1025.0;
  const std::vector<MeridianPoint> cyl{{1.0, 0.0}, {1.0, -0.5}, {0.0, -0.5}};
  int compared = 0;
  for (const double depth : {std::numeric_limits<double>::infinity(), 1.0}) {
    const Row* rows = std::isinf(depth) ? deep : shallow;
    AxisymmetricRadiationOptions o;
    o.waterDensity = rho;
    o.gravity = 9.80665;
    o.waterDepth = depth;
    o.panelSize = 0.025;
    o.waterlinePanelSize = 0.01;
    std::vector<double> w;
    for (int f = 0; f < 15; ++f) w.push_back(rows[f].omega);
    const RadiationCoefficients c = AxisymmetricRadiationSolver(cyl, o).solve(w);
    ASSERT_EQ(c.frequencies.size(), 15u);
    for (int f = 0; f < 15; ++f) {
      const Row& r = rows[f];
      const double a11 = c.addedMass[f](0, 0), b11 = c.damping[f](0, 0);
      ASSERT_NEAR(c.frequencies[f], r.omega, 1e-12);
      EXPECT_NEAR(a11 / r.a11, 1.0, 0.02) << "A11 h " << depth << " omega " << r.omega;
      EXPECT_NEAR(b11 / r.b11, 1.0, 0.02) << "B11 h " << depth << " omega " << r.omega;
      // the table's rho: the same coefficients for rho = 1000 (they scale with rho) are outside the tolerance
      EXPECT_GT(std::abs(a11 * 1000.0 / rho / r.a11 - 1.0), 0.02)
          << "A11 h " << depth << " omega " << r.omega;
      EXPECT_GT(std::abs(b11 * 1000.0 / rho / r.b11 - 1.0), 0.02)
          << "B11 h " << depth << " omega " << r.omega;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 30);
}

// Exact limits by images: omega -> 0 (rigid lid) makes surge the translation of a whole sphere in unbounded
// fluid, omega -> inf (phi = 0 on z = 0) makes heave the same: both are half the sphere's added mass
// (2/3) pi rho a^3 / 2, i.e. 1/2 of the hemisphere's displaced mass (Lamb 1932, sec. 92).
TEST(HydroRadiation, HemisphereImageLimitsAreExact) {
  const auto& s = unitHemisphere().solver;
  const RadiationCoefficients c = s.solve({1.0});
  const double m0 = 2.0 * kPi / 3.0;
  EXPECT_NEAR(c.addedMassZero(0, 0) / m0, 0.5, 0.002);
  EXPECT_NEAR(c.addedMassInfinite(2, 2) / m0, 0.5, 0.002);
}

TEST(HydroRadiation, Oc3InfiniteFrequencyAddedMassWithin2PercentOfWamit) {
  const Oc3& o = oc3();
  for (auto [i, j] : {std::pair{0, 0}, {2, 2}, {4, 4}, {0, 4}, {4, 0}, {1, 1}, {3, 3}, {1, 3}})
    EXPECT_NEAR(o.bem.addedMassInfinite(i, j) / o.wamit.addedMassInfinite(i, j), 1.0, 0.02) << i << j;
}

// B33 at three frequencies around its peak (0.5, 0.8, 1.2 rad/s), within 5 % of WAMIT
TEST(HydroRadiation, Oc3HeaveDampingWithin5PercentOfWamit) {
  const Oc3& o = oc3();
  for (double omega : {0.5, 0.8, 1.2}) {
    std::size_t f = 0;
    while (std::abs(o.wamit.frequencies[f] - omega) > 1e-3) ++f;
    EXPECT_NEAR(o.bem.damping[f](2, 2) / o.wamit.damping[f](2, 2), 1.0, 0.05) << "omega " << omega;
  }
}

// Every coefficient the issue names (A and B 11, 33, 55, 15), with the lid, at every frequency of the file,
// 0.05-5 rad/s (across the irregular frequencies of the solver without the lid, 2.69, 3.40, 4.08 and 4.60 rad/s;
// the WAMIT run removed its own: "free surface panelled to remove irregular frequencies", tests/data/oc3_hywind),
// wherever the coefficient is above 5 % of its largest value in the file: within 5 %. One exception, B11 above
// 3.45 rad/s: there the file departs from the exact value, and it is checked against that in the next test. Above
// 3 rad/s the waves reach the 6.5-m column only (its taper starts at z = -4 m, e^{-2 k 4} < 6e-4), and the surge
// damping of a vertical cylinder is exact by MacCamy & Fuchs with the Haskind relation: WAMIT's B11 is above it by
// 2.7 % at 3 rad/s, 5.7 % at 3.5, 10.6 % at 4 and 27 % at 5 (asserted below), while this BEM converges to it as
// the waterline panels shrink (+7.9 %, +2.2 %, +0.7 % at 5 rad/s for 0.25, 0.125, 0.0625 m; docs/hydro.md).
// Measured: A within 0.41 % (A33, 1.30 rad/s), B33 1.13 % (1.95), B55 0.27 %, B15 3.6 % (2.65 rad/s, 6.7 % of its
// largest), B11 up to 3.45 rad/s 4.7 % (3.45).
TEST(HydroRadiation, Oc3CoefficientsWithin5PercentOfWamitOverTheWholeFile) {
  const Oc3& o = oc3();
  ASSERT_GT(o.lidPanels, 0u);
  EXPECT_LT(o.wamit.frequencies.front(), 0.051);
  EXPECT_GT(o.wamit.frequencies.back(), 4.99);
  const std::pair<int, int> pairs[] = {{0, 0}, {2, 2}, {4, 4}, {0, 4}};
  constexpr double b11FileLimit = 3.451;  // [rad/s]
  int compared = 0, aboveIrregular = 0;
  for (bool damping : {false, true}) {
    for (auto [i, j] : pairs) {
      double largest = 0.0;
      for (std::size_t f = 0; f < o.wamit.frequencies.size(); ++f)
        largest = std::max(largest, std::abs((damping ? o.wamit.damping : o.wamit.addedMass)[f](i, j)));
      for (std::size_t f = 0; f < o.wamit.frequencies.size(); ++f) {
        const double w = o.wamit.frequencies[f];
        const double ref = (damping ? o.wamit.damping : o.wamit.addedMass)[f](i, j);
        const double got = (damping ? o.bem.damping : o.bem.addedMass)[f](i, j);
        if (std::abs(ref) < 0.05 * largest) continue;
        if (damping && i == 0 && j == 0 && w > b11FileLimit) continue;
        ++compared;
        if (w > 2.69) ++aboveIrregular;
        EXPECT_NEAR(got / ref, 1.0, 0.05) << (damping ? "B" : "A") << i + 1 << j + 1 << " omega " << w;
      }
    }
  }
  EXPECT_GT(compared, 550);  // 575
  EXPECT_GT(aboveIrregular, 200);
  // the file's B11 against the exact value where it is left out
  for (std::size_t f = 0; f < o.wamit.frequencies.size(); ++f) {
    const double w = o.wamit.frequencies[f];
    if (w < 3.999) continue;
    EXPECT_GT(o.wamit.damping[f](0, 0) / macCamyFuchsSurgeDamping(1025.0, 9.80665, 3.25, w), 1.10) << w;
  }
}

// B11 of OC3 above 3 rad/s (where the waves see the 3.25-m column only) against MacCamy & Fuchs with the Haskind
// relation, within 3 %; measured +0.26 ... +2.2 % (the largest at 5 rad/s, falling with the waterline panel size).
// Without the lid the same mesh is off by up to 140 % (4.60 rad/s) and 9 % at 3.40.
TEST(HydroRadiation, Oc3SurgeDampingAtHighFrequencyMatchesMacCamyFuchs) {
  const Oc3& o = oc3();
  int compared = 0;
  for (std::size_t f = 0; f < o.bem.frequencies.size(); ++f) {
    const double w = o.bem.frequencies[f];
    if (w < 2.999) continue;
    ++compared;
    EXPECT_NEAR(o.bem.damping[f](0, 0) / macCamyFuchsSurgeDamping(1025.0, 9.80665, 3.25, w), 1.0, 0.03) << w;
  }
  EXPECT_EQ(compared, 41);
}

// A deep vertical cylinder (a = 1, draft 10 a, deep water; 120 panels, 0.1 a, 0.02 a at the waterline; 14 on the lid)
// across its irregular frequencies (K a = 2.44, 3.83, 5.52, 7.02 ... for m = 1 at this draft: j_{1,s} coth): B11 against
// MacCamy & Fuchs with the Haskind relation at K a = 1 ... 10, within 2 % with the lid (measured -0.05 % at
// K a = 1 rising smoothly to +1.3 % at 10, first order in the panel size: +3.8 %, +0.63 % and +0.36 % at twice,
// half and a quarter of it). Without the lid K a = 10 is off by -7.3 % and K a = 4 by +1.5 % (the solver's first
// m = 1 irregular frequency, 3.83). At K a < 1 the draft (k T = 10) is no longer deep: 0.5 gives -1.5 %.
TEST(HydroRadiation, DeepCylinderSurgeDampingMatchesMacCamyFuchsWithTheLid) {
  const std::vector<MeridianPoint> cyl{{1.0, 0.0}, {1.0, -10.0}, {0.0, -10.0}};
  AxisymmetricRadiationOptions o;
  o.waterDensity = 1.0;
  o.gravity = 1.0;
  o.panelSize = 0.1;
  o.waterlinePanelSize = 0.02;
  std::vector<double> ka{1.0, 2.0, 3.0, 3.83, 4.0, 5.0, 5.52, 6.0, 7.02, 8.0, 10.0}, w;
  for (double k : ka) w.push_back(std::sqrt(k));
  const RadiationCoefficients c = AxisymmetricRadiationSolver(cyl, o).solve(w);
  for (std::size_t f = 0; f < w.size(); ++f)
    EXPECT_NEAR(c.damping[f](0, 0) / macCamyFuchsSurgeDamping(1.0, 1.0, 1.0, w[f]), 1.0, 0.02) << "K a " << ka[f];
  EXPECT_LT(c.lidPotentialRatio, 0.02);
}

// A15 = A51 and B15 = B51 with the lid over the whole file (0.05-5 rad/s): the collocation discretisation is not
// symmetric by construction, so the test bounds the measured asymmetry (docs/hydro.md gives it). Where B15 is above
// 5 % of its largest value (up to 2.65 rad/s) pointwise, elsewhere against that largest value (B15 passes through zero
// near 2.2 rad/s, and above 3 rad/s it is below 0.5 % of it; there the asymmetry is first order in the panel size,
// 7 % of B15 at 5 rad/s).
TEST(HydroRadiation, Oc3ReciprocityOfSurgePitchCoupling) {
  const Oc3& o = oc3();
  double largest = 0.0;
  for (const Matrix6d& b : o.bem.damping) largest = std::max(largest, std::abs(b(0, 4)));
  for (std::size_t f = 0; f < o.bem.frequencies.size(); ++f) {
    const Matrix6d& a = o.bem.addedMass[f];
    const Matrix6d& b = o.bem.damping[f];
    EXPECT_NEAR(a(0, 4), a(4, 0), 1e-4 * std::abs(a(0, 4))) << o.bem.frequencies[f];
    if (std::abs(b(0, 4)) > 0.05 * largest) {
      EXPECT_NEAR(b(0, 4), b(4, 0), 7e-3 * std::abs(b(0, 4))) << o.bem.frequencies[f];
    }
    EXPECT_NEAR(b(0, 4), b(4, 0), 2e-3 * largest) << o.bem.frequencies[f];
  }
  EXPECT_NEAR(o.bem.addedMassInfinite(0, 4), o.bem.addedMassInfinite(4, 0),
              1e-4 * std::abs(o.bem.addedMassInfinite(0, 4)));
}

// Energy: the radiated power of any surge/heave/pitch motion is >= 0, i.e. B is positive semi-definite, at every
// frequency of the OC3 file with the lid and on the unit hemisphere to K a = 16 (without the lid B turns negative
// near the irregular frequencies: OC3 B33 at 3.4 ... 4.6 rad/s, B15^2 > B11 B55 by 180 % at 4.60). Where a
// coefficient is at the level of the discretisation error (OC3 B33 above 4 rad/s: 3e-7 of its peak, WAMIT's own is
// 1e-4 of it) the bound is 1e-6 of the largest value.
TEST(HydroRadiation, DampingIsNeverNegative) {
  const Oc3& o = oc3();
  double largest[3] = {0, 0, 0};
  for (const Matrix6d& b : o.bem.damping)
    for (int k = 0; k < 3; ++k) largest[k] = std::max(largest[k], b(2 * k, 2 * k));
  for (std::size_t f = 0; f < o.bem.frequencies.size(); ++f) {
    const Matrix6d& b = o.bem.damping[f];
    for (int k = 0; k < 3; ++k) EXPECT_GE(b(2 * k, 2 * k), -1e-6 * largest[k]) << "B" << 2 * k + 1 << 2 * k + 1;
    // the surge-pitch block is positive semi-definite: B15^2 <= B11 B55. In theory it is of rank one (the
    // body radiates a single m = 1 far-field wave, B_ij = c a_i a_j), so the bound is met with equality up to
    // the discretisation error (measured 1.3e-3 at 5 rad/s, 5e-4 with half the panel size)
    const double b15 = 0.5 * (b(0, 4) + b(4, 0));
    EXPECT_LE(b15 * b15, b(0, 0) * b(4, 4) * (1.0 + 2e-3)) << "omega " << o.bem.frequencies[f];
  }
  std::vector<double> w;
  for (int i = 1; i <= 40; ++i) w.push_back(0.1 * i);  // K a up to 16 on the unit hemisphere
  const RadiationCoefficients c = unitHemisphere().solver.solve(w);
  for (std::size_t f = 0; f < w.size(); ++f) {
    EXPECT_GE(c.damping[f](0, 0), 0.0) << w[f];
    EXPECT_GE(c.damping[f](2, 2), 0.0) << w[f];
  }
}

// The lid changes nothing below the irregular frequencies but the discretisation error: OC3 below half the first
// (1.35 rad/s) and the hemisphere below K a = 1 (0.4 of its first, K a = 2.44), every coefficient above 5 % of its
// largest, with and without the lid, within 5e-4 (measured: OC3 4.1e-4, B33 at 1.35 rad/s, below 1 rad/s 3e-5;
// hemisphere 2.1e-4, B11 at K a = 1). Closer to the irregular frequency the solution without the lid carries its
// growing error (OC3 at 0.8 of it: B33 7.7e-3).
TEST(HydroRadiation, LidLeavesResultsBelowTheIrregularFrequencyUnchanged) {
  auto compare = [](const RadiationCoefficients& lid, const RadiationCoefficients& none, double omegaMax,
                    std::vector<std::pair<int, int>> pairs) {
    int compared = 0;
    for (bool damping : {false, true})
      for (auto [i, j] : pairs) {
        const auto& l = damping ? lid.damping : lid.addedMass;
        const auto& n = damping ? none.damping : none.addedMass;
        double largest = 0.0;
        for (const Matrix6d& m : n) largest = std::max(largest, std::abs(m(i, j)));
        for (std::size_t f = 0; f < n.size(); ++f) {
          if (lid.frequencies[f] > omegaMax || std::abs(n[f](i, j)) < 0.05 * largest) continue;
          ++compared;
          EXPECT_NEAR(l[f](i, j) / n[f](i, j), 1.0, 5e-4)
              << (damping ? "B" : "A") << i + 1 << j + 1 << " omega " << lid.frequencies[f];
        }
      }
    return compared;
  };
  EXPECT_GT(compare(oc3().bem, oc3WithoutLid().bem, 0.5 * oc3Irregular(), {{0, 0}, {2, 2}, {4, 4}, {0, 4}, {4, 0}}), 150);
  // the hemisphere's pitch about its centre is zero (A15, B55 at round-off): surge and heave only
  EXPECT_GT(compare(hulmeTableSolve(), hulmeTableSolveWithoutLid(), 1.0, {{0, 0}, {2, 2}}), 30);
  EXPECT_NEAR(hulmeTableSolve().addedMassZero(0, 0), hulmeTableSolveWithoutLid().addedMassZero(0, 0), 1e-14);
}

// The lid's unknown phi' vanishes in exact arithmetic; its size against the body's potential measures the
// discretisation error of the extended equation: OC3 4.1e-3, hemisphere 1.6e-2 (the largest at the lid panel next
// to the waterline, where the body's constant panels are seen from half a lid panel away)
TEST(HydroRadiation, LidPotentialIsSmall) {
  EXPECT_LT(oc3().bem.lidPotentialRatio, 0.01);
  EXPECT_EQ(oc3WithoutLid().bem.lidPotentialRatio, 0.0);
  EXPECT_LT(hulmeTableSolve().lidPotentialRatio, 0.03);
}

// deep water through the finite-depth path: a truncated cylinder (a = 1, draft 1) at h = 40 a agrees with h =
// inf, A(omega) and the limits (A_inf with the sea bed's image series, A(0) of surge and pitch with the layer's)
TEST(HydroRadiation, FiniteDepthTendsToDeepWater) {
  const std::vector<MeridianPoint> cyl{{1.0, 0.0}, {1.0, -1.0}, {0.0, -1.0}};
  AxisymmetricRadiationOptions o;
  o.waterDensity = 1.0;
  o.gravity = 1.0;
  o.panelSize = 0.05;
  o.waterlinePanelSize = 0.02;
  const RadiationCoefficients deep = AxisymmetricRadiationSolver(cyl, o).solve({0.7, 1.0, 1.4});
  o.waterDepth = 40.0;
  const RadiationCoefficients fin = AxisymmetricRadiationSolver(cyl, o).solve({0.7, 1.0, 1.4});
  for (std::size_t f = 0; f < 3; ++f)
    for (int i : {0, 2, 4}) {
      EXPECT_NEAR(fin.addedMass[f](i, i) / deep.addedMass[f](i, i), 1.0, 2e-3) << f << i;
      EXPECT_NEAR(fin.damping[f](i, i) / deep.damping[f](i, i), 1.0, 2e-3) << f << i;
    }
  for (auto [i, j] : {std::pair{0, 0}, std::pair{2, 2}, std::pair{4, 4}, std::pair{0, 4}}) {
    EXPECT_NEAR(fin.addedMassInfinite(i, j) / deep.addedMassInfinite(i, j), 1.0, 2e-3) << i << j;
    if (i != 2) {
      EXPECT_NEAR(fin.addedMassZero(i, j) / deep.addedMassZero(i, j), 1.0, 2e-3) << i << j;
    }
  }
}

// The truncated cylinder a = 1, draft 0.5 of the finite-depth limit tests, in units rho = g = a = 1 (deep water).
struct UnitCylinder {
  std::vector<MeridianPoint> meridian{{1.0, 0.0}, {1.0, -0.5}, {0.0, -0.5}};
  AxisymmetricRadiationOptions options;
  UnitCylinder() {
    options.waterDensity = 1.0;
    options.gravity = 1.0;
    options.panelSize = 0.05;
    options.waterlinePanelSize = 0.02;
  }
};

// The omega -> inf limit in finite depth (phi = 0 on z = 0, phi_z = 0 on the sea bed: the alternating image series of
// period 4 h, docs/hydro.md section 13) against the solver's own A(omega) in that depth at high frequency, an
// independent path (the wave part's k integral, not the image series). A truncated cylinder a = 1, draft 0.5, h = 1.5,
// with the lid (the irregular frequencies are dense up there): A(K a) - A_inf ~ c / (K a), so 2 A(80) - A(40)
// estimates A_inf. Measured against the finite-depth A_inf: A33 -2.5e-6, A55 +7.5e-5, A11 +8.1e-4, A15 +6.0e-3; the
// deep-water A_inf (which the solver wrote for finite depth before the sea-bed images) is off by -11 %, -1.6 %, -0.75 %
// and +15 %: the test tells the two apart in every entry. A(80) itself is 0.3 % below A33_inf, 11 % above the deep one.
TEST(HydroRadiation, FiniteDepthAddedMassTendsToTheSeaBedInfiniteFrequencyLimit) {
  UnitCylinder u;
  const std::vector<MeridianPoint>& cyl = u.meridian;
  AxisymmetricRadiationOptions& o = u.options;
  const RadiationCoefficients deep = AxisymmetricRadiationSolver(cyl, o).solve({});
  o.waterDepth = 1.5;
  const RadiationCoefficients fin = AxisymmetricRadiationSolver(cyl, o).solve({std::sqrt(40.0), std::sqrt(80.0)});
  struct Entry {
    int i, j;
    double tolerance;
  };
  for (const Entry& e : {Entry{2, 2, 2e-4}, Entry{4, 4, 5e-4}, Entry{0, 0, 2e-3}, Entry{0, 4, 1.5e-2}}) {
    const double extrapolated = 2.0 * fin.addedMass[1](e.i, e.j) - fin.addedMass[0](e.i, e.j);
    const double limit = fin.addedMassInfinite(e.i, e.j);
    EXPECT_NEAR(extrapolated / limit, 1.0, e.tolerance) << "A" << e.i + 1 << e.j + 1;
    EXPECT_GT(std::abs(deep.addedMassInfinite(e.i, e.j) / limit - 1.0), 3.0 * e.tolerance) << "A" << e.i + 1 << e.j + 1;
    std::printf("A%d%d: 2 A(80) - A(40) %.6f, finite-depth A_inf %.6f (%+.1e), deep A_inf %.6f\n", e.i + 1, e.j + 1,
                extrapolated, limit, extrapolated / limit - 1.0, deep.addedMassInfinite(e.i, e.j));
  }
}

// omega -> 0 in finite depth (phi_z = 0 on z = 0 and on z = -h: images of sign +1, period 2 h). Surge and pitch (m = 1,
// no net flux) have finite limits: A(omega) at K a = 1e-6 (k0 h = 1.2e-3) equals them within 2e-5 (measured 1e-6
// and better), while the deep water's rigid-lid A11(0), which the solver wrote for finite depth before, is 8 % below.
// Heave has no limit: the heaving body's volume flux A_wp w spreads through the layer as a 2-D source, phi ~ (A_wp w /
// 2 pi h) ln r, so A33(omega) grows like (rho A_wp^2 / (2 pi h)) ln(1 / k0) (k0 = sqrt(K / h) in shallow water): from
// K a = 1e-3 to 1e-5 it rises by (rho A_wp^2 / (2 pi h)) ln 10 = 2.4112, measured 2.4166 (+0.2 %). The solver flags it,
// keeps the deep-water rigid-lid value in addedMassZero(2, 2) (its .1 row), and the CSV says inf.
TEST(HydroRadiation, FiniteDepthZeroFrequencyLimitIsFiniteInSurgeAndPitchOnly) {
  UnitCylinder u;
  const std::vector<MeridianPoint>& cyl = u.meridian;
  AxisymmetricRadiationOptions& o = u.options;
  const RadiationCoefficients deep = AxisymmetricRadiationSolver(cyl, o).solve({});
  EXPECT_FALSE(deep.heaveAddedMassZeroDiverges);
  o.waterDepth = 1.5;
  const RadiationCoefficients fin = AxisymmetricRadiationSolver(cyl, o).solve({1e-3, std::sqrt(1e-5), std::sqrt(1e-3)});
  for (auto [i, j] : {std::pair{0, 0}, std::pair{4, 4}, std::pair{0, 4}, std::pair{4, 0}}) {
    EXPECT_NEAR(fin.addedMass[0](i, j) / fin.addedMassZero(i, j), 1.0, 2e-5) << "A" << i + 1 << j + 1;
    std::printf("A%d%d: A(K a = 1e-6) %.7f, finite-depth A(0) %.7f, deep A(0) %.7f\n", i + 1, j + 1,
                fin.addedMass[0](i, j), fin.addedMassZero(i, j), deep.addedMassZero(i, j));
  }
  EXPECT_GT(std::abs(deep.addedMassZero(0, 0) / fin.addedMassZero(0, 0) - 1.0), 0.05);
  EXPECT_TRUE(fin.heaveAddedMassZeroDiverges);
  const double rise = fin.addedMass[1](2, 2) - fin.addedMass[2](2, 2);
  const double predicted = kPi * kPi / (2.0 * kPi * 1.5) * std::log(10.0);  // A_wp = pi a^2, rho = 1
  EXPECT_NEAR(rise / predicted, 1.0, 0.02) << "A33(K a = 1e-5) - A33(1e-3) " << rise;
  EXPECT_EQ(fin.addedMassZero(2, 2), deep.addedMassZero(2, 2));  // the placeholder: the deep-water rigid-lid value
  const fs::path p = fs::temp_directory_path() / ("icebond_bem_zero_" + std::to_string(::getpid()) + ".csv");
  writeRadiationCsv(p, fin);
  std::ifstream in(p);
  std::string header, zeroRow;
  std::getline(in, header);
  std::getline(in, zeroRow);
  in.close();
  fs::remove(p);
  std::vector<std::string> cells;
  for (std::stringstream row(zeroRow); std::getline(row, cells.emplace_back(), ',');) {
  }
  ASSERT_GT(cells.size(), 5u) << zeroRow;
  EXPECT_EQ(cells[5], "inf") << zeroRow;  // A33 of the omega = 0 row (omega_rad_s, period_s, A11, A15, A51, A33, ...)
  EXPECT_NE(cells[2], "inf") << zeroRow;
}

TEST(HydroRadiation, WamitFileRoundTrip) {
  const Oc3& o = oc3();
  const fs::path p = fs::temp_directory_path() / ("icebond_bem_" + std::to_string(::getpid()) + ".1");
  writeWamitRadiation(p, o.bem);
  const WamitRadiation back = readWamitRadiation(p);
  fs::remove(p);
  ASSERT_EQ(back.frequencies.size(), o.bem.frequencies.size());
  ASSERT_TRUE(back.hasZero && back.hasInfinite);
  for (std::size_t f = 0; f < back.frequencies.size(); ++f) {
    EXPECT_NEAR(back.frequencies[f], o.bem.frequencies[f], 1e-8 * o.bem.frequencies[f]);
    EXPECT_LT((back.addedMass[f] - o.bem.addedMass[f]).norm(), 1e-8 * o.bem.addedMass[f].norm());
    EXPECT_LT((back.damping[f] - o.bem.damping[f]).norm(), 1e-7 * o.bem.damping[f].norm());
  }
  EXPECT_LT((back.addedMassInfinite - o.bem.addedMassInfinite).norm(), 1e-8 * o.bem.addedMassInfinite.norm());
  EXPECT_LT((back.addedMassZero - o.bem.addedMassZero).norm(), 1e-8 * o.bem.addedMassZero.norm());
}

TEST(HydroRadiation, BadInputNamesTheParameter) {
  AxisymmetricRadiationOptions o;
  auto message = [&](std::vector<MeridianPoint> m, AxisymmetricRadiationOptions opt) -> std::string {
    try {
      AxisymmetricRadiationSolver s(std::move(m), opt);
    } catch (const icebond::ParameterError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({{1, -0.5}, {0, -1}}, o).find("waterline"), std::string::npos);
  EXPECT_NE(message({{1, 0}, {1, -1}}, o).find("axis"), std::string::npos);
  EXPECT_NE(message({{1, 0}, {1, 0.5}, {0, -1}}, o).find("z <= 0"), std::string::npos);
  o.panelSize = -1.0;
  EXPECT_NE(message({{1, 0}, {0, -1}}, o).find("panel-size"), std::string::npos);
  o.panelSize = 1.0;
  o.waterDepth = 0.5;
  EXPECT_NE(message({{1, 0}, {1, -1}, {0, -1}}, o).find("sea bed"), std::string::npos);
  AxisymmetricRadiationOptions ok;
  ok.panelSize = 0.2;
  AxisymmetricRadiationSolver s({{1, 0}, {1, -1}, {0, -1}}, ok);
  EXPECT_THROW(s.solve({-1.0}), icebond::ParameterError);
  EXPECT_THROW(wettedMeridian(HullProfile({{-5, 1}, {-1, 1}})), icebond::ParameterError);
}

// the shipped Arctic Spar table's frequencies (floaters/arctic_spar/arctic_spar.ini): 200, 0.02-4 rad/s
std::vector<double> arcticSparTableFrequencies() {
  std::vector<double> w;
  for (int i = 0; i < 200; ++i) w.push_back(0.02 + i * (4.0 - 0.02) / 199);
  return w;
}

// the Arctic Spar of floaters/arctic_spar/arctic_spar.ini: its profile, depth, panels and lid, and its table, solved once
const HullProfile& arcticSparProfile() {
  static const HullProfile prof({{-204, 18}, {-3, 18}, {4, 26.34227514815947}, {20, 26.34227514815947}});
  return prof;
}
AxisymmetricRadiationOptions arcticSparOptions() {
  AxisymmetricRadiationOptions o;
  o.waterDepth = 320.0;
  o.panelSize = 2.0;
  o.waterlinePanelSize = 0.5;
  return o;
}
const RadiationCoefficients& arcticSparTable() {
  static const RadiationCoefficients c =
      AxisymmetricRadiationSolver(wettedMeridian(arcticSparProfile()), arcticSparOptions()).solve(arcticSparTableFrequencies());
  return c;
}

// Kramers-Kronig of a table, as tools/radiation_tail_deficit.py: the A(w) - A_inf that the Cummins kernel of the table
// reproduces, (2 / pi) PV int_0^{w_max} B(w') / (w'^2 - w^2) dw', B piecewise linear with B(0) = 0 and zero above the
// last row. On each piece B = alpha + beta w', and 1 / (w'^2 - w^2) = (1 / 2w) [1 / (w' - w) - 1 / (w' + w)], in closed
// form (the logarithms of |w' - w| of neighbouring pieces cancel at their common end: the principal value).
double kramersKronigAddedMass(const RadiationCoefficients& c, int i, int j, double omega) {
  std::vector<double> x{0.0}, b{0.0};
  for (std::size_t f = 0; f < c.frequencies.size(); ++f) {
    x.push_back(c.frequencies[f]);
    b.push_back(c.damping[f](i, j));
  }
  auto primitive = [&](double alpha, double beta, double t) {  // of (alpha + beta t) / (t^2 - omega^2)
    return (beta * t + (alpha + beta * omega) * std::log(std::abs(t - omega)) - beta * t -
            (alpha - beta * omega) * std::log(t + omega)) /
           (2.0 * omega);
  };
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double beta = (b[k + 1] - b[k]) / (x[k + 1] - x[k]), alpha = b[k] - beta * x[k];
    sum += primitive(alpha, beta, x[k + 1]) - primitive(alpha, beta, x[k]);
  }
  return 2.0 / kPi * sum;
}

// The Arctic Spar's table against its own A_inf by Kramers-Kronig (tools/radiation_tail_deficit.py's check) at the
// natural frequencies (heave 0.2584, surge 0.0232, pitch 0.1611 rad/s): the part of A(w) - A_inf that B above the
// table's 4 rad/s would have to carry, i.e. what the Cummins kernel lacks. With the deep-water A_inf (before the sea-bed
// images) it was 2.2e5 kg in A33 (1.45 % of A33(w_n)), 1.0e5 kg in A11 (0.05 %), 2.0e9 kg m^2 in A55 (0.08 %): the sea
// bed's share of A(w), which no B carries. With the finite-depth A_inf: measured A33 1.5e4 kg (0.10 %, the 5,000-m
// water's value: the tail above 4 rad/s), A11 -1.3e3 and -9.4e3 kg (0.005 %), A55 -7.6e7 kg m^2 (0.003 %), A15 0.008 %.
TEST(HydroRadiation, ArcticSparTableAndItsInfiniteFrequencyLimitAreKramersKronigConsistent) {
  const RadiationCoefficients& c = arcticSparTable();
  struct Entry {
    int i, j;
    double omega, tolerance;  // [rad/s], of A(w_n)
  };
  for (const Entry& e : {Entry{2, 2, 0.2584, 3e-3}, Entry{0, 0, 0.0232, 2e-4}, Entry{0, 0, 0.1611, 2e-4},
                         Entry{4, 4, 0.1611, 3e-4}, Entry{0, 4, 0.1611, 3e-4}}) {
    std::size_t f = 1;
    while (f + 1 < c.frequencies.size() && c.frequencies[f] < e.omega) ++f;
    const double t = (e.omega - c.frequencies[f - 1]) / (c.frequencies[f] - c.frequencies[f - 1]);
    const double a = (1 - t) * c.addedMass[f - 1](e.i, e.j) + t * c.addedMass[f](e.i, e.j);
    const double deficit = (a - c.addedMassInfinite(e.i, e.j)) - kramersKronigAddedMass(c, e.i, e.j, e.omega);
    EXPECT_LT(std::abs(deficit / a), e.tolerance) << "A" << e.i + 1 << e.j + 1 << " at " << e.omega << ": " << deficit;
    std::printf("A%d%d at %.4f rad/s: A - A_inf %.4e, Kramers-Kronig %.4e, deficit %.4e (%.3f %% of A)\n", e.i + 1,
                e.j + 1, e.omega, a - c.addedMassInfinite(e.i, e.j), kramersKronigAddedMass(c, e.i, e.j, e.omega), deficit,
                100.0 * deficit / a);
  }
}

// The Arctic Spar (floaters/arctic_spar/arctic_spar.ini: its panels, lid and table) in heave, one degree of freedom:
// (M + A_inf) x'' + int K(t - s) x'(s) ds + C x = 0 with K from the computed B33(omega) (RadiationMemory, the
// Cummins path of the scenes). Its free decay must decay, with the damping ratio predicted by the frequency
// domain, zeta = B33(w_n) / (2 (M + A33(w_n)) w_n), within 10 %.
TEST(HydroRadiation, ArcticSparHeaveFreeDecayMatchesPredictedDamping) {
  const HullProfile& prof = arcticSparProfile();
  const AxisymmetricRadiationOptions o = arcticSparOptions();
  const std::vector<double> w = arcticSparTableFrequencies();
  const RadiationCoefficients& c = arcticSparTable();
  const double mass = 209450778.46372536;  // kg, arctic_spar.ini
  const double rw = prof.radiusAt(0.0);
  const double c33 = o.waterDensity * o.gravity * kPi * rw * rw;
  // natural frequency with A33(omega): fixed point of omega^2 (M + A33(omega)) = C33, A33 interpolated
  auto interp = [&](double omega, int which) {
    std::size_t f = 1;
    while (f + 1 < w.size() && w[f] < omega) ++f;
    const double t = (omega - w[f - 1]) / (w[f] - w[f - 1]);
    const auto& v = which == 0 ? c.addedMass : c.damping;
    return (1 - t) * v[f - 1](2, 2) + t * v[f](2, 2);
  };
  double wn = std::sqrt(c33 / (mass + c.addedMassInfinite(2, 2)));
  for (int it = 0; it < 50; ++it) wn = std::sqrt(c33 / (mass + interp(wn, 0)));
  const double zetaPredicted = interp(wn, 1) / (2.0 * (mass + interp(wn, 0)) * wn);
  // time domain
  RadiationMemory memory(RetardationFunction::fromDamping(c.frequencies, c.damping, 0.1, 200.0));
  const double inertia = mass + c.addedMassInfinite(2, 2), dt = 0.02;
  HullState st;
  st.position(2) = 1.0;
  std::vector<double> t, z;
  for (int step = 0; step < 40000; ++step) {
    const double f = memory.wrench(st)(2);
    HullState next = st;
    next.velocity(2) += dt * (f - c33 * st.position(2)) / inertia;
    next.position(2) += dt * next.velocity(2);
    next.time += dt;
    memory.advance(st, next, dt);
    st = next;
    t.push_back(st.time);
    z.push_back(st.position(2));
  }
  const DecayEstimate d = estimateDecay(t, z, 0.0, 20);
  ASSERT_TRUE(d.valid());
  EXPECT_GT(d.dampingRatio, 0.0);
  EXPECT_NEAR(d.dampingRatio / zetaPredicted, 1.0, 0.10)
      << "measured " << d.dampingRatio << " predicted " << zetaPredicted << " period " << d.period;
  EXPECT_NEAR(d.period, 2.0 * kPi / wn, 0.02 * 2.0 * kPi / wn);
  std::printf("Arctic Spar heave: T_n %.2f s (predicted %.2f s), zeta %.3e (predicted %.3e)\n", d.period,
              2.0 * kPi / wn, d.dampingRatio, zetaPredicted);
}

// Not a check: the study behind docs/hydro.md (panel convergence and timing on the Arctic Spar, the OC3 files
// for tools/plot_radiation_oc3.py). Run: ICEBOND_RADIATION_OUT=DIR test_hydro --gtest_also_run_disabled_tests
//   --gtest_filter='*DISABLED_RadiationStudy*'
TEST(HydroRadiation, DISABLED_RadiationStudy) {
  const char* dir = std::getenv("ICEBOND_RADIATION_OUT");
  const fs::path out = dir ? fs::path(dir) : fs::temp_directory_path();
  // OC3 at the test resolution, written for the plot, and the time of its set-up and 100 frequencies with and
  // without the lid
  writeWamitRadiation(out / "oc3_bem.1", oc3().bem);
  writeRadiationCsv(out / "oc3_bem.csv", oc3().bem);
  writeWamitRadiation(out / "oc3_bem_without_lid.1", oc3WithoutLid().bem);
  std::printf("OC3: %zu + %zu panels, reciprocity |A15-A51|/|A15| %.1e, |B15-B51|/|B15| %.1e (all frequencies)\n",
              oc3().panels, oc3().lidPanels, oc3().bem.reciprocityErrorAddedMass, oc3().bem.reciprocityErrorDamping);
  for (double waterline : {0.25, 0.125})
    for (bool lid : {false, true}) {
      AxisymmetricRadiationOptions o = oc3Options(lid);
      o.waterlinePanelSize = waterline;
      const auto t0 = std::chrono::steady_clock::now();
      const AxisymmetricRadiationSolver s(oc3Meridian(), o);
      const auto t1 = std::chrono::steady_clock::now();
      const RadiationCoefficients c = s.solve(oc3().wamit.frequencies);
      const auto t2 = std::chrono::steady_clock::now();
      std::printf("OC3 1 / %.3f m, lid %d: %zu + %zu panels, %zu + %zu k nodes, set-up %.3f s, 100 frequencies %.3f s\n",
                  waterline, int(lid), s.panelCount(), s.lidPanelCount(), s.waveNodeCount(), s.lidWaveNodeCount(),
                  std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
    }
  const HullProfile prof({{-204, 18}, {-3, 18}, {4, 26.34227514815947}, {20, 26.34227514815947}});
  const std::vector<double> w = arcticSparTableFrequencies();
  // B15 passes through zero near 2.2 rad/s: its asymmetry against its largest value
  auto asymmetry = [](const RadiationCoefficients& c) {
    double largest = 0.0, worst = 0.0;
    for (const Matrix6d& b : c.damping) {
      largest = std::max(largest, std::abs(b(0, 4)));
      worst = std::max(worst, std::abs(b(0, 4) - b(4, 0)));
    }
    return worst / largest;
  };
  std::printf(
      "| panel size / waterline [m] | panels | lid panels | k nodes | set-up [s] | 200 frequencies [s] | A33(inf) [kg] | "
      "A33(0.26) [kg] | B33(0.26) [kg/s] | A11(0.16) [kg] | B11(0.16) [kg/s] | B55(0.26) [kg m^2/s] | B33(4) [kg/s] | "
      "B11(4) [kg/s] | max |B15 - B51| / max |B15| | phi' / phi |\n");
  for (double ps : {8.0, 4.0, 2.0, 1.0, 0.5}) {
    AxisymmetricRadiationOptions o;
    o.waterDepth = 320.0;
    o.panelSize = ps;
    o.waterlinePanelSize = ps / 4;
    const auto t0 = std::chrono::steady_clock::now();
    const AxisymmetricRadiationSolver s(wettedMeridian(prof), o);
    const auto t1 = std::chrono::steady_clock::now();
    const RadiationCoefficients c = s.solve(w);
    const auto t2 = std::chrono::steady_clock::now();
    const std::size_t f26 = 12, f16 = 7, f4 = 199;  // omega = 0.26, 0.16, 4 rad/s
    std::printf(
        "| %.1f / %.3f | %zu | %zu | %zu | %.2f | %.2f | %.5e | %.5e | %.5e | %.5e | %.5e | %.5e | %.4e | %.4e | %.1e | "
        "%.1e |\n",
        ps, ps / 4, s.panelCount(), s.lidPanelCount(), s.waveNodeCount(),
        std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
        c.addedMassInfinite(2, 2), c.addedMass[f26](2, 2), c.damping[f26](2, 2), c.addedMass[f16](0, 0),
        c.damping[f16](0, 0), c.damping[f26](4, 4), c.damping[f4](2, 2), c.damping[f4](0, 0), asymmetry(c),
        c.lidPotentialRatio);
    if (ps == 2.0) {
      writeWamitRadiation(out / "arctic_spar_bem.1", c);
      writeRadiationCsv(out / "arctic_spar_bem.csv", c);
      std::printf("check: w[12] = %.4f, w[7] = %.4f, w[199] = %.4f\n", w[f26], w[f16], w[f4]);
    }
  }
}
