#include "hydro/wamit_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "ice/validation.h"

namespace icebond::hydro {

void WamitScaling::validate() const {
  requireRange("water-density", density, 1.0, true, 2000.0, true);
  requireRange("gravity", gravity, 0.0, false, 100.0, true);
  requirePositive("wamit-ulen", length);
}

namespace {

struct LineReader {
  std::filesystem::path file;
  std::ifstream in;
  long number = 0;
  std::string text;
  explicit LineReader(const std::filesystem::path& f) : file(f), in(f) {
    if (!in) throw WamitFormatError("WAMIT file '" + f.string() + "': cannot open");
  }
  // next non-blank line split into tokens; false at end of file
  bool next(std::vector<std::string>& tokens) {
    while (std::getline(in, text)) {
      ++number;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      std::istringstream s(text);
      tokens.clear();
      for (std::string t; s >> t;) tokens.push_back(t);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw WamitFormatError("WAMIT file '" + file.string() + "' line " + std::to_string(number) + ": " + what +
                           " (line: \"" + text + "\")");
  }
  double real(const std::string& token, const char* field) const {
    std::string t = token;
    std::replace(t.begin(), t.end(), 'D', 'E');
    std::replace(t.begin(), t.end(), 'd', 'e');
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      fail(std::string("field ") + field + " = '" + token + "' is not a finite number");
    return v;
  }
  int index(const std::string& token, const char* field) const {
    const double v = real(token, field);
    if (v != std::floor(v) || v < 1 || v > 6)
      fail(std::string("DOF index ") + field + " = '" + token + "' must be an integer in [1, 6] (one body)");
    return int(v) - 1;
  }
};

// L^k with k = base + (number of rotational indices)
double lengthPower(double length, int base, int i, int j) {
  return std::pow(length, base + (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0));
}

}  // namespace

WamitRadiation readWamitRadiation(const std::filesystem::path& file, const WamitScaling& sc) {
  sc.validate();
  LineReader r(file);
  struct Block {
    Matrix6d a = Matrix6d::Zero(), b = Matrix6d::Zero();
    Eigen::Matrix<bool, 6, 6> seen = Eigen::Matrix<bool, 6, 6>::Constant(false);
  };
  std::map<double, Block> finite;  // keyed by period
  Block zero, infinite;
  bool anyZero = false, anyInfinite = false;
  std::vector<std::string> tok;
  long rows = 0;
  while (r.next(tok)) {
    if (tok.size() != 4 && tok.size() != 5)
      r.fail("expected 'PER I J Abar [Bbar]' (4 or 5 fields), got " + std::to_string(tok.size()) + " fields");
    const double per = r.real(tok[0], "PER");
    const int i = r.index(tok[1], "I"), j = r.index(tok[2], "J");
    const double abar = r.real(tok[3], "Abar");
    Block* blk;
    if (per < 0) {
      blk = &zero;
      anyZero = true;
    } else if (per == 0) {
      blk = &infinite;
      anyInfinite = true;
    } else {
      if (tok.size() != 5) r.fail("finite period " + tok[0] + " needs the damping column Bbar (5 fields)");
      blk = &finite[per];
    }
    if (blk->seen(i, j)) r.fail("duplicate entry for PER " + tok[0] + ", I " + tok[1] + ", J " + tok[2]);
    blk->seen(i, j) = true;
    const double scaleA = sc.density * lengthPower(sc.length, 3, i, j);
    blk->a(i, j) = scaleA * abar;
    if (per > 0) {
      const double omega = 2.0 * M_PI / per;
      blk->b(i, j) = scaleA * omega * r.real(tok[4], "Bbar");
    }
    ++rows;
  }
  if (rows == 0) throw WamitFormatError("WAMIT file '" + file.string() + "': no data lines");
  WamitRadiation out;
  out.hasZero = anyZero;
  out.hasInfinite = anyInfinite;
  out.addedMassZero = zero.a;
  out.addedMassInfinite = infinite.a;
  // ascending omega = descending period
  for (auto it = finite.rbegin(); it != finite.rend(); ++it) {
    out.frequencies.push_back(2.0 * M_PI / it->first);
    out.addedMass.push_back(it->second.a);
    out.damping.push_back(it->second.b);
  }
  return out;
}

Matrix6d readWamitHydrostatics(const std::filesystem::path& file, const WamitScaling& sc) {
  sc.validate();
  LineReader r(file);
  Matrix6d c = Matrix6d::Zero();
  Eigen::Matrix<bool, 6, 6> seen = Eigen::Matrix<bool, 6, 6>::Constant(false);
  std::vector<std::string> tok;
  long rows = 0;
  while (r.next(tok)) {
    if (tok.size() != 3)
      r.fail("expected 'I J Cbar' (3 fields), got " + std::to_string(tok.size()) + " fields");
    const int i = r.index(tok[0], "I"), j = r.index(tok[1], "J");
    if (seen(i, j)) r.fail("duplicate entry for I " + tok[0] + ", J " + tok[1]);
    seen(i, j) = true;
    c(i, j) = sc.density * sc.gravity * lengthPower(sc.length, 2, i, j) * r.real(tok[2], "Cbar");
    ++rows;
  }
  if (rows == 0) throw WamitFormatError("WAMIT file '" + file.string() + "': no data lines");
  return c;
}

}  // namespace icebond::hydro
