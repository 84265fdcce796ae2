#pragma once
// Parameter checks that throw with the parameter's name, its value and the allowed range.
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace icebond {

// Thrown for any invalid input parameter; the message names parameter, value and range.
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Require lo (<|<=) value (<|<=) hi; also rejects NaN and infinity.
inline void requireRange(const std::string& name, double value, double lo, bool loInclusive, double hi,
                         bool hiInclusive) {
  const bool okLo = loInclusive ? value >= lo : value > lo;
  const bool okHi = hiInclusive ? value <= hi : value < hi;
  if (!std::isfinite(value) || !okLo || !okHi) {
    std::ostringstream s;
    s.precision(10);
    s << "parameter '" << name << "' = " << value << " is out of range: allowed " << (loInclusive ? "[" : "(")
      << lo << ", " << hi << (hiInclusive ? "]" : ")");
    throw ParameterError(s.str());
  }
}

inline void requirePositive(const std::string& name, double value) {
  requireRange(name, value, 0.0, false, std::numeric_limits<double>::max(), true);
}

inline void requireNonNegative(const std::string& name, double value) {
  requireRange(name, value, 0.0, true, std::numeric_limits<double>::max(), true);
}

}  // namespace icebond
