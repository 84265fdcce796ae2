// The radiation solver's coefficients written as a WAMIT .1 file and as CSV
// (hydro/axisymmetric_radiation.h).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/validation.h"
#include "hydro/axisymmetric_radiation.h"

namespace icebond::hydro {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

namespace {
constexpr int kPairs[9][2] = {{0, 0}, {0, 4}, {1, 1}, {1, 3}, {2, 2}, {3, 1}, {3, 3}, {4, 0}, {4, 4}};
}

void writeWamitRadiation(const std::filesystem::path& file, const RadiationCoefficients& c,
                         const WamitScaling& sc) {
  sc.validate();
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
  out << std::scientific << std::setprecision(9);
  auto scale = [&](int i, int j) { return sc.density * std::pow(sc.length, 3 + (i >= 3) + (j >= 3)); };
  auto row = [&](double per, int i, int j, double abar, const double* bbar) {
    out << std::setw(17) << per << ' ' << std::setw(5) << i + 1 << ' ' << std::setw(5) << j + 1 << ' '
        << std::setw(17) << abar;
    if (bbar) out << ' ' << std::setw(17) << *bbar;
    out << '\n';
  };
  for (const auto& pr : kPairs)
    row(-1.0, pr[0], pr[1], c.addedMassZero(pr[0], pr[1]) / scale(pr[0], pr[1]), nullptr);
  for (const auto& pr : kPairs)
    row(0.0, pr[0], pr[1], c.addedMassInfinite(pr[0], pr[1]) / scale(pr[0], pr[1]), nullptr);
  for (std::size_t f = c.frequencies.size(); f-- > 0;) {
    const double omega = c.frequencies[f], per = 2.0 * kPi / omega;
    for (const auto& pr : kPairs) {
      const double b = c.damping[f](pr[0], pr[1]) / (scale(pr[0], pr[1]) * omega);
      row(per, pr[0], pr[1], c.addedMass[f](pr[0], pr[1]) / scale(pr[0], pr[1]), &b);
    }
  }
  if (!out) throw std::runtime_error("error writing '" + file.string() + "'");
}

void writeRadiationCsv(const std::filesystem::path& file, const RadiationCoefficients& c) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
  out << "omega_rad_s,period_s,A11_kg,A15_kgm,A51_kgm,A33_kg,A55_kgm2,B11_kg_s,B15_kgm_s,B51_kgm_s,B33_kg_s,"
         "B55_kgm2_s\n";
  out << std::setprecision(10);
  auto line = [&](double omega, double per, const Matrix6d& a, const Matrix6d* b) {
    out << omega << ',' << per << ',' << a(0, 0) << ',' << a(0, 4) << ',' << a(4, 0) << ',' << a(2, 2) << ','
        << a(4, 4);
    for (int k = 0; k < 5; ++k) {
      const int i[5] = {0, 0, 4, 2, 4}, j[5] = {0, 4, 0, 2, 4};
      out << ',' << (b ? (*b)(i[k], j[k]) : 0.0);
    }
    out << '\n';
  };
  Matrix6d zero = c.addedMassZero;
  if (c.heaveAddedMassZeroDiverges) zero(2, 2) = std::numeric_limits<double>::infinity();
  line(0.0, std::numeric_limits<double>::infinity(), zero, nullptr);
  for (std::size_t f = 0; f < c.frequencies.size(); ++f)
    line(c.frequencies[f], 2.0 * kPi / c.frequencies[f], c.addedMass[f], &c.damping[f]);
  line(std::numeric_limits<double>::infinity(), 0.0, c.addedMassInfinite, nullptr);
  if (!out) throw std::runtime_error("error writing '" + file.string() + "'");
}

}  // namespace icebond::hydro
