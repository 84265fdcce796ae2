#include "hydro/wamit_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "common/validation.h"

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
  bool unterminated = false;  // the last line had no line ending (a file cut short)
  explicit LineReader(const std::filesystem::path& f) : file(f) {
    if (std::filesystem::is_directory(f)) throw WamitFormatError("WAMIT file '" + f.string() + "' is a directory");
    in.open(f, std::ios::binary);
    if (!in) throw WamitFormatError("WAMIT file '" + f.string() + "': cannot open");
  }
  // next non-blank line split into tokens; false at end of file
  bool next(std::vector<std::string>& tokens) {
    while (std::getline(in, text)) {
      ++number;
      if (in.eof()) unterminated = true;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      if (text.find('\0') != std::string::npos) fail("a NUL byte (a binary or damaged file)");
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
    if (t.find_first_of("xXpP") != std::string::npos)
      fail(std::string("field ") + field + " = '" + token + "' is not a decimal number");
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(t.c_str(), &end);
    if (errno == ERANGE && std::abs(v) > 1.0) fail(std::string("field ") + field + " = '" + token + "' overflows a double");
    if (errno == ERANGE) v = 0.0;  // underflow: below 1e-308 of the file's units
    if (end == t.c_str() || *end != '\0' || !std::isfinite(v))
      fail(std::string("field ") + field + " = '" + token + "' is not a finite number");
    return v;
  }
  // Called at the end: a last line without a line ending is a file cut short (perhaps inside a number).
  void requireComplete() const {
    if (unterminated) fail("the last line has no line ending: the file looks cut short");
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
    long firstLine = 0;
    std::string label;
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
    if (blk->firstLine == 0) {
      blk->firstLine = r.number;
      blk->label = "PER " + tok[0];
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
  r.requireComplete();
  // structural completeness: every period holds the same (I, J) pairs (a deleted line would be a zero)
  if (!finite.empty()) {
    const Block& ref = finite.rbegin()->second;  // the longest period, the first in WAMIT's order
    auto same = [&](const Block& b) {
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (b.seen(i, j) != ref.seen(i, j))
            throw WamitFormatError("WAMIT file '" + file.string() + "': " + b.label + " (from line " +
                                   std::to_string(b.firstLine) + ") " + (b.seen(i, j) ? "has" : "lacks") + " the pair I " +
                                   std::to_string(i + 1) + ", J " + std::to_string(j + 1) + " that " + ref.label +
                                   (ref.seen(i, j) ? " has" : " lacks") + ": a line is missing or extra");
    };
    for (const auto& [per, b] : finite) same(b);
    if (anyZero) same(zero);
    if (anyInfinite) same(infinite);
  }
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

WamitExcitation readWamitExcitation(const std::filesystem::path& file, const WamitScaling& sc) {
  sc.validate();
  LineReader r(file);
  struct Cell {
    Eigen::Matrix<std::complex<double>, 6, 1> x = Eigen::Matrix<std::complex<double>, 6, 1>::Zero();
    Eigen::Matrix<bool, 6, 1> seen = Eigen::Matrix<bool, 6, 1>::Constant(false);
    long line = 0;
  };
  std::map<double, std::map<double, Cell>> byPeriod;  // period -> heading -> DOFs
  std::vector<double> headingOrder;
  std::vector<std::string> tok;
  long rows = 0;
  while (r.next(tok)) {
    if (tok.size() != 7)
      r.fail("expected 'PER BETA I |Xbar| phase Re Im' (7 fields), got " + std::to_string(tok.size()) + " fields");
    const double per = r.real(tok[0], "PER"), beta = r.real(tok[1], "BETA");
    if (!(per > 0)) r.fail("field PER = '" + tok[0] + "' must be a finite period > 0 in a .3 file");
    const int i = r.index(tok[2], "I");
    const double re = r.real(tok[5], "Re"), im = r.real(tok[6], "Im");
    (void)r.real(tok[3], "|Xbar|");
    (void)r.real(tok[4], "phase");
    Cell& c = byPeriod[per][beta];
    if (c.line == 0) c.line = r.number;
    if (c.seen(i)) r.fail("duplicate entry for PER " + tok[0] + ", BETA " + tok[1] + ", I " + tok[2]);
    c.seen(i) = true;
    const double scale = sc.density * sc.gravity * std::pow(sc.length, i < 3 ? 2 : 3);
    c.x(i) = scale * std::complex<double>(re, im);
    if (byPeriod.size() == 1 && std::find(headingOrder.begin(), headingOrder.end(), beta) == headingOrder.end())
      headingOrder.push_back(beta);
    ++rows;
  }
  if (rows == 0) throw WamitFormatError("WAMIT file '" + file.string() + "': no data lines");
  r.requireComplete();
  WamitExcitation out;
  out.headings = headingOrder;
  out.dofs = byPeriod.rbegin()->second.begin()->second.seen;
  for (auto it = byPeriod.rbegin(); it != byPeriod.rend(); ++it) {  // ascending frequency
    if (it->second.size() != headingOrder.size())
      throw WamitFormatError("WAMIT file '" + file.string() + "': PER " + std::to_string(it->first) + " has " +
                             std::to_string(it->second.size()) + " headings, the first period " +
                             std::to_string(headingOrder.size()) + ": lines are missing or extra");
    out.frequencies.push_back(2.0 * M_PI / it->first);
    for (double beta : headingOrder) {
      auto h = it->second.find(beta);
      if (h == it->second.end())
        throw WamitFormatError("WAMIT file '" + file.string() + "': PER " + std::to_string(it->first) +
                               " lacks heading " + std::to_string(beta));
      if (h->second.seen != out.dofs)
        throw WamitFormatError("WAMIT file '" + file.string() + "': PER " + std::to_string(it->first) + ", BETA " +
                               std::to_string(beta) + " (from line " + std::to_string(h->second.line) +
                               ") does not hold the DOFs of the other periods: a line is missing or extra");
      out.force.push_back(h->second.x);
    }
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
  r.requireComplete();
  return c;
}

}  // namespace icebond::hydro
