#pragma once
// A strict INI file for definition files (floater/floater.h): [section], key = value, '#' or ';'
// comments (a whole line, or after whitespace), indented lines continuing a value. Keys are
// "section.key"; every key of the file must be one the reader asked for, exactly once, and numbers are
// plain decimals (std::from_chars: no hex, no locale, overflow named). Every error is a ParameterError
// naming the file, the line and the key.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "hydro/hull_load.h"

namespace icebond::scenes {

class IniFile {
 public:
  // kind names the file in messages ("floater" -> "floater file F:12: ...").
  IniFile(const std::filesystem::path& file, std::string kind);

  bool has(const std::string& key);
  std::string text(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  std::vector<double> numbers(const std::string& key);
  double number(const std::string& key, double fallback);
  // 6 values: the diagonal; 36: row by row
  hydro::Matrix6d matrix(const std::string& key);
  // relative to the file's folder
  std::filesystem::path path(const std::string& key);
  // Every key in the file must have been asked for.
  void rejectUnknown() const;
  int lineOf(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail(int line, const std::string& what) const;
  const std::string& file() const { return m_file; }

 private:
  struct Value {
    std::string text;
    int line = 0;
  };
  std::string m_file, m_kind;
  std::map<std::string, Value> m_values;
  std::set<std::string> m_known;
};

}  // namespace icebond::scenes
