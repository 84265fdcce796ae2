#include "runtime/ini_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/decimal.h"
#include "common/validation.h"

namespace icebond::scenes {
namespace fs = std::filesystem;

IniFile::IniFile(const fs::path& file, std::string kind) : m_file(file.string()), m_kind(std::move(kind)) {
  std::ifstream in(file);
  if (!in) throw ParameterError(m_kind + ": cannot open '" + m_file + "'");
  std::string line, section, last;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find('\0') != std::string::npos) fail(n, "a NUL byte");
    for (std::size_t k = 0; k < line.size(); ++k)  // a comment starts a line or follows whitespace
      if ((line[k] == '#' || line[k] == ';') && (k == 0 || std::isspace(static_cast<unsigned char>(line[k - 1])))) {
        line.erase(k);
        break;
      }
    const std::string t = trimmed(line);
    if (t.empty()) continue;
    // an indented line without '=' continues the previous key's value (matrices over several lines)
    if (std::isspace(static_cast<unsigned char>(line.front())) && t.find('=') == std::string::npos && !last.empty()) {
      m_values[last].text += " " + t;
      continue;
    }
    last.clear();
    if (t.front() == '[') {
      if (t.back() != ']') fail(n, "'" + t + "' is not a [section]");
      section = trimmed(t.substr(1, t.size() - 2));
      if (section.empty()) fail(n, "an empty [section]");
      continue;
    }
    const std::size_t eq = t.find('=');
    if (eq == std::string::npos) fail(n, "'" + t + "' is not 'key = value'");
    if (section.empty()) fail(n, "'" + t + "' comes before any [section]");
    const std::string key = section + "." + trimmed(t.substr(0, eq));
    const std::string value = trimmed(t.substr(eq + 1));
    if (value.empty()) fail(n, "'" + key + "' has no value");
    if (m_values.count(key)) fail(n, "'" + key + "' is given twice (first on line " + std::to_string(m_values[key].line) + ")");
    m_values[key] = {value, n};
    last = key;
  }
}

bool IniFile::has(const std::string& key) {
  m_known.insert(key);
  return m_values.count(key) > 0;
}

std::string IniFile::text(const std::string& key, const std::string& fallback) {
  m_known.insert(key);
  auto it = m_values.find(key);
  return it == m_values.end() ? fallback : it->second.text;
}

std::string IniFile::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
  const std::string v = text(key, fallback);
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "'" + v + "' is not one of " + list);
  return v;
}

std::vector<double> IniFile::numbers(const std::string& key) {
  m_known.insert(key);
  std::vector<double> out;
  auto it = m_values.find(key);
  if (it == m_values.end()) return out;
  std::string s = it->second.text;
  for (char& c : s)
    if (c == ',') c = ' ';
  std::istringstream words(s);
  std::string w;
  while (words >> w) {
    double v = 0.0;
    const DecimalParse parsed = parseDecimal(w, v);
    if (parsed == DecimalParse::OutOfRange) fail(key, "'" + w + "' is out of the range of a double");
    if (parsed != DecimalParse::Ok) fail(key, "'" + w + "' is not a finite decimal number");
    out.push_back(v);
  }
  return out;
}

double IniFile::number(const std::string& key, double fallback) {
  if (!has(key)) return fallback;
  const std::vector<double> v = numbers(key);
  if (v.size() != 1) fail(key, "needs one number, not " + std::to_string(v.size()));
  return v[0];
}

hydro::Matrix6d IniFile::matrix(const std::string& key) {
  const std::vector<double> v = numbers(key);
  hydro::Matrix6d m = hydro::Matrix6d::Zero();
  if (v.empty()) return m;
  if (v.size() == 6) {
    for (int i = 0; i < 6; ++i) m(i, i) = v[i];
  } else if (v.size() == 36) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) m(i, j) = v[6 * i + j];
  } else {
    fail(key, "needs 6 numbers (the diagonal) or 36 (row by row), not " + std::to_string(v.size()));
  }
  return m;
}

fs::path IniFile::path(const std::string& key) {
  const std::string v = text(key, "");
  if (v.empty()) return {};
  const fs::path p(v);
  return p.is_absolute() ? p : fs::path(m_file).parent_path() / p;
}

void IniFile::rejectUnknown() const {
  for (const auto& [key, v] : m_values)
    if (!m_known.count(key)) {
      std::string list;
      for (const auto& k : m_known) list += (list.empty() ? "" : ", ") + k;
      throw ParameterError(m_kind + " file " + m_file + ":" + std::to_string(v.line) + ": unknown key '" + key +
                           "' (known: " + list + ")");
    }
}

int IniFile::lineOf(const std::string& key) const {
  auto it = m_values.find(key);
  return it == m_values.end() ? 0 : it->second.line;
}

void IniFile::fail(const std::string& key, const std::string& what) const {
  const int n = lineOf(key);
  throw ParameterError(m_kind + " file " + m_file + (n ? ":" + std::to_string(n) : "") + ": '" + key + "' " + what);
}

void IniFile::fail(int line, const std::string& what) const {
  throw ParameterError(m_kind + " file " + m_file + ":" + std::to_string(line) + ": " + what);
}

}  // namespace icebond::scenes
