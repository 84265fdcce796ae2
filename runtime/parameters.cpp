#include "runtime/parameters.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "common/decimal.h"
#include "common/file_error.h"

namespace icebond::scenes {
namespace {
// --set and --config text may carry line ends as well as blanks
std::string trim(const std::string& s) { return trimmed(s, " \t\r\n"); }
std::string formatReal(double v) { return formatShortest(v); }
// common/decimal.h's rule, with the surrounding blanks and a leading '+' a command line may carry
DecimalParse parseReal(const std::string& text, double& out) {
  std::string t = trim(text);
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  return parseDecimal(t, out);
}
std::string rangeText(const Parameters::Spec& s) {
  std::ostringstream r;
  const bool infiniteHi = std::isinf(s.hi);  // infinity itself is never accepted
  r << (s.loInclusive ? "[" : "(") << formatReal(s.lo) << ", " << (infiniteHi ? "inf" : formatReal(s.hi))
    << (s.hiInclusive && !infiniteHi ? "]" : ")");
  return r.str();
}
}  // namespace

void Parameters::real(const std::string& key, double value, const std::string& unit, const std::string& description,
                      double lo, double hi, bool loInclusive, bool hiInclusive) {
  Spec s;
  s.key = key;
  s.kind = Kind::Real;
  s.value = formatReal(value);
  s.unit = unit;
  s.description = description;
  s.lo = lo;
  s.hi = hi;
  s.loInclusive = loInclusive;
  s.hiInclusive = hiInclusive;
  s.defaultValue = s.value;
  if (!m_specs.count(key)) m_order.push_back(key);
  m_specs[key] = s;
}

void Parameters::positive(const std::string& key, double value, const std::string& unit,
                          const std::string& description) {
  real(key, value, unit, description, 0.0, std::numeric_limits<double>::infinity(), false, true);
}

void Parameters::integer(const std::string& key, long value, const std::string& description, long lo, long hi) {
  Spec s;
  s.key = key;
  s.kind = Kind::Integer;
  s.value = std::to_string(value);
  s.description = description;
  s.lo = double(lo);
  s.hi = double(hi);
  s.defaultValue = s.value;
  if (!m_specs.count(key)) m_order.push_back(key);
  m_specs[key] = s;
}

void Parameters::text(const std::string& key, const std::string& value, const std::string& description,
                      std::vector<std::string> choices) {
  Spec s;
  s.key = key;
  s.kind = Kind::Text;
  s.value = value;
  s.description = description;
  s.choices = std::move(choices);
  s.defaultValue = s.value;
  if (!m_specs.count(key)) m_order.push_back(key);
  m_specs[key] = s;
}

const Parameters::Spec& Parameters::spec(const std::string& key) const {
  auto it = m_specs.find(key);
  if (it == m_specs.end()) {
    std::string known;
    for (const auto& k : m_order) known += (known.empty() ? "" : ", ") + k;
    throw ParameterError("unknown parameter '" + key + "' (known: " + known + ")");
  }
  return it->second;
}

void Parameters::set(const std::string& key, const std::string& value) {
  spec(key);  // throws for unknown keys
  Spec& s = m_specs[key];
  s.value = trim(value);
  s.wasSet = true;
  check(s);
}

void Parameters::setAssignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || trim(assignment.substr(0, eq)).empty())
    throw ParameterError("malformed --set '" + assignment + "': expected key=value");
  set(trim(assignment.substr(0, eq)), assignment.substr(eq + 1));
}

void Parameters::loadIni(const std::filesystem::path& file) {
  if (std::filesystem::is_directory(file))
    throw ParameterError("--config '" + file.string() + "' is a directory; give a file of key = value lines (e.g. DIR/scene.ini)");
  std::ifstream in(file);
  if (!in) throw ParameterError("cannot read config file '" + file.string() + "'");
  // the rules of the floater files (runtime/ini_file.h): '#' or ';' comments, whole lines or after
  // whitespace; each key once; no [sections] (a scene's keys have none)
  std::string line;
  int number = 0;
  std::map<std::string, int> seen;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    for (std::size_t k = 1; k < line.size(); ++k)
      if ((line[k] == '#' || line[k] == ';') && (line[k - 1] == ' ' || line[k - 1] == '\t')) {
        line.resize(k);
        break;
      }
    std::string t = trim(line);
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    if (t[0] == '[')
      throw ParameterError(where + "'" + t + "': a scene's keys have no [sections]; give key = value lines only");
    const auto eq = t.find('=');
    if (eq == std::string::npos) throw ParameterError(where + "expected 'key = value', got '" + t + "'");
    const std::string key = trim(t.substr(0, eq));
    if (const auto it = seen.find(key); it != seen.end())
      throw ParameterError(where + "key '" + key + "' is given twice (first on line " + std::to_string(it->second) + ")");
    seen[key] = number;
    try {
      set(key, t.substr(eq + 1));
    } catch (const ParameterError& e) {
      throw ParameterError(where + e.what());
    }
  }
}

void Parameters::check(const Spec& s) const {
  if (s.kind == Kind::Text) {
    if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), s.value) == s.choices.end()) {
      std::string c;
      for (const auto& x : s.choices) c += (c.empty() ? "" : ", ") + x;
      throw ParameterError("parameter '" + s.key + "' = '" + s.value + "' is not one of: " + c);
    }
    return;
  }
  double v = 0.0;
  const DecimalParse parsed = parseReal(s.value, v);
  if (parsed == DecimalParse::OutOfRange)
    throw ParameterError("parameter '" + s.key + "' = '" + s.value + "' is out of the range of a double; allowed " +
                         rangeText(s));
  if (parsed != DecimalParse::Ok)
    throw ParameterError("parameter '" + s.key + "' = '" + s.value + "' is not a finite decimal number (allowed " +
                         rangeText(s) + ")");
  if (s.kind == Kind::Integer && v != std::floor(v))
    throw ParameterError("parameter '" + s.key + "' = '" + s.value + "' is not an integer");
  const bool okLo = s.loInclusive ? v >= s.lo : v > s.lo;
  const bool okHi = s.hiInclusive ? v <= s.hi : v < s.hi;
  if (!okLo || !okHi)
    throw ParameterError("parameter '" + s.key + "' = " + s.value + (s.unit.empty() ? "" : " " + s.unit) +
                         " is out of range: allowed " + rangeText(s));
}

double Parameters::getReal(const std::string& key) const {
  const Spec& s = spec(key);
  check(s);
  double v = 0;
  parseReal(s.value, v);
  return v;
}

long Parameters::getInteger(const std::string& key) const { return std::lround(getReal(key)); }

std::string Parameters::getText(const std::string& key) const {
  const Spec& s = spec(key);
  check(s);
  return s.value;
}

bool Parameters::isSet(const std::string& key) const { return spec(key).wasSet; }

bool Parameters::given(const std::string& key) const {
  const Spec& s = spec(key);
  if (!s.wasSet) return false;
  if (s.kind == Kind::Text) return s.value != s.defaultValue;
  return std::stod(s.value) != std::stod(s.defaultValue);  // "2" and "2.0" are the same value
}

void Parameters::validateAll() const {
  for (const auto& [k, s] : m_specs) check(s);
}

void Parameters::writeIni(const std::filesystem::path& file, const std::string& header) const {
  std::ofstream out(file);
  if (!out) throw FileError("cannot write '" + file.string() + "'");
  out << "# " << header << "\n# every resolved parameter; rerun with: icebond run <scene> --config this-file\n";
  for (const auto& k : m_order) {
    const Spec& s = m_specs.at(k);
    out << "\n# " << s.description;
    if (!s.unit.empty()) out << " [" << s.unit << "]";
    out << "\n" << k << " = " << s.value << "\n";
  }
}

void Parameters::printHelp(std::ostream& out) const {
  for (const auto& k : m_order) {
    const Spec& s = m_specs.at(k);
    out << "  " << std::left << std::setw(28) << k << " = " << std::setw(12) << s.value;
    out << (s.unit.empty() ? "" : " [" + s.unit + "]") << "  " << s.description;
    if (s.kind != Kind::Text && (std::isfinite(s.lo) || std::isfinite(s.hi))) out << "  " << rangeText(s);
    if (!s.choices.empty()) {
      std::string c;
      for (const auto& x : s.choices) c += (c.empty() ? "" : "|") + x;
      out << "  {" << c << "}";
    }
    out << "\n";
  }
}

}  // namespace icebond::scenes
