#pragma once
// Scene parameters: declared with default, unit, description and allowed range; set from the
// command line (--set key=value) or an INI file of the same keys; every resolved value is written
// to DIR/scene.ini so a run can be repeated. Unknown keys and out-of-range values throw
// ParameterError naming the key, the value and the allowed range.
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "common/validation.h"

namespace icebond::scenes {

using icebond::ParameterError;

class Parameters {
 public:
  enum class Kind { Real, Integer, Text };
  struct Spec {
    std::string key;
    Kind kind = Kind::Real;
    std::string value;  // current value (default until set)
    std::string unit;
    std::string description;
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loInclusive = true;
    bool hiInclusive = true;
    std::vector<std::string> choices;  // Text: allowed values (empty: any)
    bool wasSet = false;
    std::string defaultValue;  // as declared
  };

  // Declarations (a scene declares each key once; redeclaring replaces the default).
  void real(const std::string& key, double value, const std::string& unit, const std::string& description,
            double lo = -std::numeric_limits<double>::infinity(), double hi = std::numeric_limits<double>::infinity(),
            bool loInclusive = true, bool hiInclusive = true);
  void positive(const std::string& key, double value, const std::string& unit, const std::string& description);
  void integer(const std::string& key, long value, const std::string& description, long lo, long hi);
  void text(const std::string& key, const std::string& value, const std::string& description,
            std::vector<std::string> choices = {});

  // Setting.
  void set(const std::string& key, const std::string& value);
  void setAssignment(const std::string& assignment);  // "key=value"
  void loadIni(const std::filesystem::path& file);    // "key = value" lines, '#'/';' comments, [sections] ignored

  // Typed reads (validate on read).
  double getReal(const std::string& key) const;
  long getInteger(const std::string& key) const;
  std::string getText(const std::string& key) const;
  bool isSet(const std::string& key) const;
  // Set to a value other than its default: what the user chose, also when the parameters come back
  // from a scene.ini (a rerun with --config, or a resume), which lists every key.
  bool given(const std::string& key) const;
  bool has(const std::string& key) const { return m_specs.count(key) != 0; }

  // Checks every value against its declaration.
  void validateAll() const;
  void writeIni(const std::filesystem::path& file, const std::string& header) const;
  void printHelp(std::ostream& out) const;
  const std::map<std::string, Spec>& specs() const { return m_specs; }
  const std::vector<std::string>& order() const { return m_order; }  // the keys as declared

 private:
  const Spec& spec(const std::string& key) const;
  void check(const Spec& s) const;
  std::map<std::string, Spec> m_specs;
  std::vector<std::string> m_order;
};

}  // namespace icebond::scenes
