#include "calibration/bond_calibration.h"
#include "runtime/output.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <system_error>

#include "common/validation.h"

namespace icebond::scenes {

namespace fs = std::filesystem;

void BondCalibrationRequest::validate() const {
  requireRange("elastic-modulus", elasticModulus, 1e6, true, 1e12, true);
  requireRange("flexural-strength", flexuralStrength, 1e3, true, 1e9, true);
  requireRange("shear-strength-ratio", shearToTensileStrength, 0.0, false, 100.0, true);
  requireRange("modulus-tolerance", modulusTolerance, 1e-4, true, 0.5, true);
  requireRange("strength-tolerance", strengthTolerance, 1e-4, true, 0.5, true);
  requireRange("max-runs", maxRuns, 1, true, 100, true);
  requireRange("modulus-ratio-guess", modulusRatioGuess, 0.01, true, 100.0, true);
  requireRange("strength-ratio-guess", strengthRatioGuess, 0.01, true, 100.0, true);
  beam.validate();
}

fs::path defaultCalibrationCacheDir() {
  if (const char* c = std::getenv("ICEBOND_CALIBRATION_CACHE"); c && *c) return fs::path(c);
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "icebond" / "calibration";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "icebond" / "calibration";
  return {};
}

namespace {

// The shortest text that reads back as exactly v.
std::string exact(double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

std::string criterionName(const FourPointBendingSetup& s) {
  if (s.criterion) return s.criterion->name();
  return ice::BeamStressCriterion(s.normalStress).name();
}

void addMaterial(std::vector<std::pair<std::string, std::string>>& k, const std::string& prefix,
                 const ice::Material& m) {
  k.emplace_back(prefix + "_youngs_modulus_Pa", exact(m.youngsModulus));
  k.emplace_back(prefix + "_poisson_ratio", exact(m.poissonRatio));
  k.emplace_back(prefix + "_density_kg_per_m3", exact(m.density));
  k.emplace_back(prefix + "_restitution", exact(m.restitution));
  k.emplace_back(prefix + "_friction", exact(m.friction));
}

// FNV-1a, 64 bit: names the cache file (the stored key decides a hit).
std::string hashHex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

// The result lines shared by the cache entry and --out.
void writeResult(std::ostream& f, const BondCalibration& c) {
  f << "# bond parameters found (k_n = E_b / D; tau_c = ratio sigma_c)\n"
    << "bond_youngs_modulus_Pa=" << exact(c.bondYoungsModulus) << "\n"
    << "bond_strength_Pa=" << exact(c.bondStrength) << "\n"
    << "bond_shear_strength_Pa=" << exact(c.bondShearStrength) << "\n"
    << "# the four-point beam with them (Eq. 10, Eq. 9)\n"
    << "beam_modulus_Pa=" << exact(c.beamModulus) << "\n"
    << "flexural_strength_Pa=" << exact(c.flexuralStrength) << "\n";
}

struct CacheLookup {
  bool hit = false;
  BondCalibration value;
};

CacheLookup lookUp(const fs::path& file, const std::vector<std::pair<std::string, std::string>>& key, std::ostream* log) {
  CacheLookup r;
  std::error_code ec;
  if (!fs::exists(file, ec)) return r;
  const auto m = readKeyValues(file);
  for (const auto& [k, v] : key) {
    const auto it = m.find(k);
    if (it == m.end() || it->second != v) {
      if (log) *log << "calibration cache: " << file.string() << " has another key (" << k << "); not used\n";
      return r;
    }
  }
  try {
    BondCalibration& c = r.value;
    c.bondYoungsModulus = std::stod(m.at("bond_youngs_modulus_Pa"));
    c.bondStrength = std::stod(m.at("bond_strength_Pa"));
    c.bondShearStrength = std::stod(m.at("bond_shear_strength_Pa"));
    c.beamModulus = std::stod(m.at("beam_modulus_Pa"));
    c.flexuralStrength = std::stod(m.at("flexural_strength_Pa"));
    c.calibrationRuns = std::stoi(m.at("calibration_runs"));
    c.converged = true;
    c.fromCache = true;
    c.cacheFile = file;
    r.hit = true;
  } catch (const std::exception& e) {
    if (log) *log << "calibration cache: " << file.string() << " is incomplete (" << e.what() << "); not used\n";
  }
  return r;
}

// Writes the entry; false (and a line on log) when it could not.
bool store(const fs::path& file, const std::vector<std::pair<std::string, std::string>>& key, const BondCalibration& c,
           std::ostream* log) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  const fs::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f(tmp);
    if (!f) {
      if (log) *log << "calibration cache: cannot write " << tmp.string() << "; result not cached\n";
      return false;
    }
    f << "# IceBond bond calibration (calibration/bond_calibration.h); the key lines must all match\n";
    for (const auto& [k, v] : key) f << k << "=" << v << "\n";
    writeResult(f, c);
    f << "calibration_runs=" << c.calibrationRuns << "\n";
    if (!f) {
      if (log) *log << "calibration cache: writing " << tmp.string() << " failed; result not cached\n";
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    if (log) *log << "calibration cache: cannot rename to " << file.string() << " (" << ec.message() << ")\n";
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

BondCalibrationRun bend(FourPointBendingSetup s, double bondModulus, double bondStrength, double shearRatio,
                        std::ostream* log) {
  s.bond.youngsModulus = bondModulus;
  s.bond.tensileStrength = bondStrength;
  s.bond.shearStrength = shearRatio * bondStrength;
  const FourPointBendingResult r = runFourPointBending(s);
  BondCalibrationRun run{bondModulus, bondStrength, r.beamModulus, r.flexuralStrength, r.failed, r.wallSeconds};
  if (log) {
    *log << std::setprecision(5) << "  run: E_b = " << bondModulus * 1e-9 << " GPa, sigma_c = " << bondStrength * 1e-6
         << " MPa -> E_beam = " << r.beamModulus * 1e-9 << " GPa, sigma_f = " << r.flexuralStrength * 1e-6 << " MPa"
         << (r.failed ? "" : " (no failure within the pin travel)") << "  [" << std::setprecision(3) << r.wallSeconds
         << " s]\n";
    log->flush();
  }
  return run;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> calibrationKeyFields(const BondCalibrationRequest& q) {
  const FourPointBendingGeometry g = fourPointBendingGeometry(q.beam);
  const FourPointBendingSetup& s = q.beam;
  std::vector<std::pair<std::string, std::string>> k;
  k.emplace_back("icebond_version", ICEBOND_VERSION);
  k.emplace_back("thickness_m", exact(g.thickness));
  k.emplace_back("layers", std::to_string(s.layers));
  k.emplace_back("diameter_m", exact(g.diameter));
  k.emplace_back("target_elastic_modulus_Pa", exact(q.elasticModulus));
  k.emplace_back("target_flexural_strength_Pa", exact(q.flexuralStrength));
  k.emplace_back("shear_to_tensile_strength", exact(q.shearToTensileStrength));
  k.emplace_back("modulus_tolerance", exact(q.modulusTolerance));
  k.emplace_back("strength_tolerance", exact(q.strengthTolerance));
  k.emplace_back("width_m", exact(g.width));
  k.emplace_back("support_span_m", exact(g.supportSpan));
  k.emplace_back("loading_span_m", exact(g.loadingSpan));
  k.emplace_back("overhang_m", exact(g.overhang));
  k.emplace_back("pin_radius_m", exact(g.pinRadius));
  k.emplace_back("pin_speed_m_per_s", exact(s.pinSpeed));
  k.emplace_back("ramp_time_s", exact(s.rampTime));
  k.emplace_back("time_step_s", exact(s.timeStep));
  k.emplace_back("sample_interval_s", exact(s.sampleInterval));
  k.emplace_back("gravity_m_per_s2", exact(s.gravity));
  k.emplace_back("bond_poisson_ratio", exact(s.bond.poissonRatio));
  k.emplace_back("bond_radius_multiplier", exact(s.bond.radiusMultiplier));
  k.emplace_back("bond_damping", exact(s.bond.dampingRatio));
  k.emplace_back("bond_criterion", criterionName(s));
  addMaterial(k, "ice", s.ice);
  addMaterial(k, "pin", s.pin);
  return k;
}

BondCalibration calibrateBonds(const BondCalibrationRequest& q, std::ostream* log) {
  q.validate();
  const auto wallStart = std::chrono::steady_clock::now();
  const auto key = calibrationKeyFields(q);
  std::string keyText;
  for (const auto& [k, v] : key) keyText += k + "=" + v + "\n";
  const fs::path dir = q.cacheDir.empty() ? defaultCalibrationCacheDir() : q.cacheDir;
  const fs::path file = (q.useCache && !dir.empty()) ? dir / ("bond-calibration-" + hashHex(keyText) + ".ini") : fs::path();
  const FourPointBendingGeometry geometry = fourPointBendingGeometry(q.beam);
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count(); };

  if (!file.empty()) {
    CacheLookup c = lookUp(file, key, log);
    if (c.hit) {
      c.value.beam = geometry;
      c.value.wallSeconds = seconds();
      if (log)
        *log << "calibration served from the cache: " << file.string() << " (made with " << c.value.calibrationRuns
             << " bending runs)\n";
      return c.value;
    }
  }

  // root finder in log space (see the header): the Jacobian of (log E_beam, log sigma_f) with respect
  // to (log E_b, log sigma_c) is the identity by the two scalings
  BondCalibration best;
  best.beam = geometry;
  double x = std::log(q.elasticModulus / q.modulusRatioGuess);       // log E_b
  double y = std::log(q.flexuralStrength / q.strengthRatioGuess);    // log sigma_c
  FourPointBendingSetup beam = q.beam;
  double bestScore = 1e300;
  const BondCalibrationRun* previous = nullptr;
  if (log)
    *log << "calibrating bonds for E = " << q.elasticModulus * 1e-9 << " GPa (+-" << q.modulusTolerance * 100
         << " %), sigma_f = " << q.flexuralStrength * 1e-6 << " MPa (+-" << q.strengthTolerance * 100
         << " %), tau_c/sigma_c = " << q.shearToTensileStrength << "\n";
  best.runs.reserve(std::size_t(q.maxRuns));
  while (int(best.runs.size()) < q.maxRuns) {
    best.runs.push_back(bend(beam, std::exp(x), std::exp(y), q.shearToTensileStrength, log));
    const BondCalibrationRun& r = best.runs.back();
    if (!r.failed) {
      // the beam did not break within the pin travel: allow twice the travel and repeat the point
      const double travel = beam.maxTravel > 0 ? beam.maxTravel : 0.02 * beam.thickness;
      beam.maxTravel = 2.0 * travel;
      continue;
    }
    if (r.beamModulus <= 0 || r.flexuralStrength <= 0) {  // no linear range: nothing to scale
      best.failureReason = "the run at E_b = " + std::to_string(r.bondModulus) + " Pa, sigma_c = " +
                           std::to_string(r.bondStrength) + " Pa gave no linear range (beam modulus " +
                           std::to_string(r.beamModulus) + " Pa, flexural strength " + std::to_string(r.flexuralStrength) +
                           " Pa): the beam failed at once; the targets are out of the beam's reach";
      break;
    }
    const double eE = std::log(r.beamModulus / q.elasticModulus), eS = std::log(r.flexuralStrength / q.flexuralStrength);
    const double relE = std::abs(r.beamModulus / q.elasticModulus - 1.0);
    const double relS = std::abs(r.flexuralStrength / q.flexuralStrength - 1.0);
    const double score = std::max(relE / q.modulusTolerance, relS / q.strengthTolerance);
    if (score < bestScore) {
      bestScore = score;
      best.hasResult = true;
      best.bondYoungsModulus = r.bondModulus;
      best.bondStrength = r.bondStrength;
      best.bondShearStrength = q.shearToTensileStrength * r.bondStrength;
      best.beamModulus = r.beamModulus;
      best.flexuralStrength = r.flexuralStrength;
    }
    if (score <= 1.0) {
      best.converged = true;
      break;
    }
    // next point, coordinate by coordinate: the scaling step (slope 1), or regula falsi when this run
    // and the previous one lie on both sides of the target; a modulus already within half its
    // tolerance is left alone (moving it can switch the failure path, docs/calibration.md)
    auto next = [](double at, double error, double prevAt, double prevError, bool havePrevious) {
      if (havePrevious && error * prevError < 0 && at != prevAt) return at - error * (at - prevAt) / (error - prevError);
      return at - error;
    };
    const bool havePrevious = previous != nullptr;
    const double px = havePrevious ? std::log(previous->bondModulus) : 0.0;
    const double py = havePrevious ? std::log(previous->bondStrength) : 0.0;
    const double pE = havePrevious ? std::log(previous->beamModulus / q.elasticModulus) : 0.0;
    const double pS = havePrevious ? std::log(previous->flexuralStrength / q.flexuralStrength) : 0.0;
    previous = &r;
    // sigma_f can jump across the target between two sigma_c less than 0.5 % apart (the failure path
    // switches); bisecting sigma_c further does not help, so move E_b within its tolerance instead,
    // which gives the failure another path
    const bool stalled = havePrevious && eS * pS < 0 && std::abs(y - py) < 0.005;
    if (stalled)
      x += std::abs(eE) > 0.2 * q.modulusTolerance ? -eE : (eE <= 0 ? 0.3 : -0.3) * q.modulusTolerance;
    else if (relE > 0.5 * q.modulusTolerance)
      x = next(x, eE, px, pE, havePrevious);
    y = next(y, eS, py, pS, havePrevious);
  }
  best.bendingRuns = int(best.runs.size());
  best.calibrationRuns = best.bendingRuns;
  if (!best.converged && best.failureReason.empty()) {
    std::ostringstream why;
    why.precision(4);
    if (!best.hasResult)
      why << "the beam did not break in any of the " << best.bendingRuns << " bending runs (the pin travel doubled "
          << "each time, up to " << beam.maxTravel << " m): with sigma_c = " << std::exp(y) * 1e-6
          << " MPa it is stronger than the travel reaches; a target sigma_f of " << q.flexuralStrength * 1e-6
          << " MPa needs more runs (--max-runs) or is out of reach";
    else
      why << "the closest of " << best.bendingRuns << " bending runs gave E_beam = " << best.beamModulus * 1e-9
          << " GPa (" << 100 * (best.beamModulus / q.elasticModulus - 1) << " %, tolerance " << 100 * q.modulusTolerance
          << " %) and sigma_f = " << best.flexuralStrength * 1e-6 << " MPa ("
          << 100 * (best.flexuralStrength / q.flexuralStrength - 1) << " %, tolerance " << 100 * q.strengthTolerance
          << " %); raise --max-runs or the tolerances";
    best.failureReason = why.str();
  }
  if (best.converged && !file.empty() && store(file, key, best, log)) best.cacheFile = file;
  best.wallSeconds = seconds();
  if (log && best.hasResult)
    *log << std::setprecision(6) << (best.converged ? "converged" : "NOT converged") << " after " << best.bendingRuns
         << " bending runs (" << std::setprecision(3) << best.wallSeconds << " s): E_b = " << std::setprecision(6)
         << best.bondYoungsModulus * 1e-9 << " GPa, sigma_c = " << best.bondStrength * 1e-6 << " MPa -> E_beam = "
         << best.beamModulus * 1e-9 << " GPa, sigma_f = " << best.flexuralStrength * 1e-6 << " MPa"
         << (best.converged ? "" : " (the closest run)") << "\n";
  if (log && !best.converged) *log << "NOT converged: " << best.failureReason << "\n";
  return best;
}

void writeCalibrationIni(const BondCalibration& c, const BondCalibrationRequest& q, const fs::path& file) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  std::ofstream f(file);
  if (!f) throw std::runtime_error("cannot write '" + file.string() + "'");
  f << "# IceBond " ICEBOND_VERSION " bond calibration (icebond calibrate; calibration/bond_calibration.h)\n";
  writeResult(f, c);
  f << "bending_runs=" << c.bendingRuns << "\n"
    << "calibration_runs=" << c.calibrationRuns << "\n"
    << "from_cache=" << (c.fromCache ? "true" : "false") << "\n"
    << "converged=" << (c.converged ? "true" : "false") << "\n"
    << "# the key: the beam and targets this calibration belongs to\n";
  for (const auto& [k, v] : calibrationKeyFields(q)) f << k << "=" << v << "\n";
  f << "span_to_thickness=" << exact(c.beam.supportSpan / c.beam.thickness) << "\n";
  if (!f) throw std::runtime_error("writing '" + file.string() + "' failed");
}

ice::BondType calibratedBondType(const BondCalibration& c, const BondCalibrationRequest& q) {
  ice::BondType t = q.beam.bond;
  t.youngsModulus = c.bondYoungsModulus;
  t.tensileStrength = c.bondStrength;
  t.shearStrength = c.bondShearStrength;
  return t;
}

BondCalibrationRequest sheetCalibrationRequest(double thickness, int layers, double elasticModulus,
                                               double flexuralStrength, double poissonRatio) {
  BondCalibrationRequest q;
  q.elasticModulus = elasticModulus;
  q.flexuralStrength = flexuralStrength;
  FourPointBendingSetup& s = q.beam;
  s.thickness = thickness;
  s.layers = layers;
  s.pinSpeed = kCalibrationPinSpeed;
  s.bond.dampingRatio = 0.1;
  s.ice.poissonRatio = poissonRatio;
  s.bond.poissonRatio = poissonRatio;
  s.ice.youngsModulus = elasticModulus;  // the sheet's modulus is also the particles' Hertz contact modulus
  q.validate();
  return q;
}

}  // namespace icebond::scenes
