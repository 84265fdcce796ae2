#include "mooring/moordyn_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "common/decimal.h"
#include "common/validation.h"

namespace icebond::mooring {

namespace {

enum class Section { FrontMatter, LineTypes, Points, Lines, Failure, Options, Outputs, Done };

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> out;
  std::string t;
  while (s >> t) out.push_back(t);
  return out;
}

struct PointEntry {
  bool fixed = false;  // else vessel/coupled
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct LineEntry {
  int id = 0;
  std::string type;
  int pointA = 0, pointB = 0;
  double length = 0;
  int segments = 0;
  int fileLine = 0;
};

class Parser {
 public:
  explicit Parser(std::string source) : m_source(std::move(source)) {}

  [[noreturn]] void fail(const std::string& message) const {
    std::ostringstream s;
    s << "MoorDyn file '" << m_source << "' line " << m_lineNumber << " (" << sectionName() << "): " << message;
    throw ParameterError(s.str());
  }

  double number(const std::string& text, const std::string& column) const {
    double v = 0.0;
    if (parseDecimal(text, v) != DecimalParse::Ok)
      fail("column '" + column + "' = '" + text + "' is not a number; allowed: a finite real number");
    return v;
  }

  int integer(const std::string& text, const std::string& column) const {
    const double v = number(text, column);
    if (v != std::floor(v) || std::abs(v) > 1e9)
      fail("column '" + column + "' = '" + text + "' is not an integer; allowed: an integer");
    return static_cast<int>(v);
  }

  std::string sectionName() const {
    switch (m_section) {
      case Section::FrontMatter: return "front matter";
      case Section::LineTypes: return "LINE TYPES";
      case Section::Points: return "POINTS";
      case Section::Lines: return "LINES";
      case Section::Failure: return "FAILURE";
      case Section::Options: return "OPTIONS";
      case Section::Outputs: return "OUTPUTS";
      case Section::Done: return "end";
    }
    return "?";
  }

  void header(const std::string& line) {
    const std::string u = upper(line);
    auto has = [&](const char* k) { return u.find(k) != std::string::npos; };
    if (has("NEED THIS LINE")) {
      m_section = Section::Done;
      return;
    }
    if (has("MOORDYN") || has("INPUT FILE")) {  // the title line
      m_section = Section::FrontMatter;
      m_headerRowsLeft = 0;
      return;
    }
    if (has("ROD") || has("BOD")) fail("section '" + line + "' is not supported (rods and bodies); allowed: LINE TYPES, POINTS, LINES, FAILURE, OPTIONS, OUTPUTS");
    if (has("LINE TYPES") || has("LINE DICTIONARY"))
      m_section = Section::LineTypes;
    else if (has("POINT") || has("CONNECTION") || has("NODE PROPERTIES"))
      m_section = Section::Points;
    else if (has("LINE"))
      m_section = Section::Lines;
    else if (has("FAILURE"))
      m_section = Section::Failure;
    else if (has("OPTIONS"))
      m_section = Section::Options;
    else if (has("OUTPUT"))
      m_section = Section::Outputs;
    else
      fail("unknown section '" + line + "'; allowed: LINE TYPES, POINTS, LINES, FAILURE, OPTIONS, OUTPUTS");
    const bool table = m_section == Section::LineTypes || m_section == Section::Points || m_section == Section::Lines ||
                       m_section == Section::Failure;
    m_headerRowsLeft = table ? 2 : 0;
  }

  void lineType(const std::vector<std::string>& t) {
    if (t.size() != 10)
      fail("a line type needs 10 columns (Name Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx), found " +
           std::to_string(t.size()) + " (MoorDyn v1 files are not supported)");
    LineProperties p;
    p.name = t[0];
    p.diameter = number(t[1], "Diam");
    p.massPerLength = number(t[2], "Mass/m");
    for (char c : t[3])
      if (std::isalpha(static_cast<unsigned char>(c)) && c != 'e' && c != 'E')
        fail("column 'EA' = '" + t[3] + "' is not a number (nonlinear stiffness tables are not supported); allowed: a positive real number");
    p.axialStiffness = number(t[3], "EA");
    const double ba = number(t[4], "BA/-zeta");
    if (ba < 0) {
      p.internalDampingRatio = -ba;
      p.internalDamping = 0;
    } else {
      p.internalDamping = ba;
    }
    const double ei = number(t[5], "EI");
    if (ei != 0) fail("column 'EI' = '" + t[5] + "': bending stiffness is not supported; allowed: 0");
    p.normalDragCoefficient = number(t[6], "Cd");
    p.normalAddedMassCoefficient = number(t[7], "Ca");
    p.tangentialDragCoefficient = number(t[8], "CdAx");
    p.tangentialAddedMassCoefficient = number(t[9], "CaAx");
    try {
      p.validate();
    } catch (const ParameterError& e) {
      fail(e.what());
    }
    if (m_types.count(p.name)) fail("line type '" + p.name + "' is defined twice");
    m_types[p.name] = p;
  }

  void point(const std::vector<std::string>& t) {
    if (t.size() != 9)
      fail("a point needs 9 columns (ID Attachment X Y Z Mass Volume CdA Ca), found " + std::to_string(t.size()));
    const int id = integer(t[0], "ID");
    const std::string kind = upper(t[1]);
    PointEntry p;
    if (kind == "FIXED" || kind == "FIX" || kind == "ANCHOR")
      p.fixed = true;
    else if (kind == "VESSEL" || kind == "VES" || kind == "COUPLED" || kind == "CPLD" || kind == "VESSEL1")
      p.fixed = false;
    else
      fail("point " + t[0] + " attachment '" + t[1] + "' is not supported; allowed: Fixed/Anchor, Vessel/Coupled");
    p.position = Eigen::Vector3d(number(t[2], "X"), number(t[3], "Y"), number(t[4], "Z"));
    const double mass = number(t[5], "Mass"), volume = number(t[6], "Volume");
    if (!p.fixed && (mass != 0 || volume != 0))
      fail("point " + t[0] + ": a mass or volume on a coupled point is not supported; allowed: Mass = 0, Volume = 0");
    (void)number(t[7], "CdA");
    (void)number(t[8], "Ca");
    if (m_points.count(id)) fail("point " + t[0] + " is defined twice");
    m_points[id] = p;
  }

  void line(const std::vector<std::string>& t) {
    if (t.size() != 6 && t.size() != 7)
      fail("a line needs 6 or 7 columns (ID LineType AttachA AttachB UnstrLen NumSegs [LineOutputs]), found " +
           std::to_string(t.size()));
    LineEntry l;
    l.id = integer(t[0], "ID");
    l.type = t[1];
    l.pointA = integer(t[2], "AttachA");
    l.pointB = integer(t[3], "AttachB");
    l.length = number(t[4], "UnstrLen");
    if (l.length <= 0) fail("column 'UnstrLen' = '" + t[4] + "' is out of range; allowed: (0, inf) m");
    l.segments = integer(t[5], "NumSegs");
    if (l.segments < 1) fail("column 'NumSegs' = '" + t[5] + "' is out of range; allowed: [1, 100000]");
    l.fileLine = m_lineNumber;
    m_lines.push_back(l);
  }

  void failure(const std::vector<std::string>& t) {
    if (t.size() != 4) fail("a failure needs 4 columns (Point Line(s) FailTime FailTen), found " + std::to_string(t.size()));
    const int pointId = integer(t[0], "Point");
    std::vector<int> lines;
    std::stringstream list(t[1]);
    std::string item;
    while (std::getline(list, item, ',')) lines.push_back(integer(item, "Line(s)"));
    const double time = number(t[2], "FailTime"), tension = number(t[3], "FailTen");
    if (time <= 0) fail("column 'FailTime' = '" + t[2] + "' is out of range; allowed: (0, inf) s");
    if (tension <= 0) fail("column 'FailTen' = '" + t[3] + "' is out of range; allowed: (0, inf) N");
    for (int id : lines) m_failures.push_back({pointId, id, time, tension, m_lineNumber});
  }

  void option(const std::vector<std::string>& t, MoorDynInput& out) {
    if (t.size() < 2) fail("an option needs a value and a name");
    const std::string name = t[1], key = upper(name);
    auto value = [&] { return number(t[0], name); };
    auto& env = out.config.environment;
    if (key == "DTM")
      out.config.maximumLineTimeStep = value();
    else if (key == "G" || key == "GRAVITY")
      env.gravity = value();
    else if (key == "RHO" || key == "RHOW" || key == "WTRDNSTY")
      env.waterDensity = value();
    else if (key == "WTRDPTH" || key == "DEPTH" || key == "WTRDEPTH") {
      env.waterDepth = value();
      m_depthGiven = true;
    } else if (key == "KBOT" || key == "KB")
      env.seabedStiffness = value();
    else if (key == "CBOT" || key == "CB")
      env.seabedDamping = value();
    else if (key == "FRICTIONCOEFFICIENT" || key == "MU") {
      env.seabedFrictionCoefficient = value();
      env.frictionModel = SeabedFrictionModel::MoorDynSaturatedDamping;
    } else if (key == "FRICDAMP")
      env.frictionDamping = value();
    else if (key == "STATDYNFRICSCALE")
      env.staticDynamicFrictionScale = value();
    else if (key == "WAVEKIN" || key == "CURRENTS") {
      if (value() != 0) fail("option '" + name + "' = " + t[0] + ": waves and currents are not supported; allowed: 0");
      out.ignoredOptions.push_back(name + " = 0 (no waves or currents, as here)");
    } else if (key == "DTIC" || key == "TMAXIC" || key == "THRESHIC") {
      const double v = value();
      if (!(v > 0)) fail("option '" + name + "' = " + t[0] + " is out of range; allowed: (0, inf)");
      auto& ic = out.initialConditions;
      (key == "DTIC" ? ic.interval : key == "TMAXIC" ? ic.maximumTime : ic.threshold) = v;
      ic.given = true;
    } else if (key == "TSCHEME") {
      std::string v = t[0];
      for (char& ch : v) ch = char(std::toupper(static_cast<unsigned char>(ch)));
      if (v == "EULER")
        out.config.timeScheme = LineTimeScheme::Euler;
      else if (v == "HEUN")
        out.config.timeScheme = LineTimeScheme::Heun;
      else if (v == "RK2")
        out.config.timeScheme = LineTimeScheme::RK2;
      else if (v == "RK4")
        out.config.timeScheme = LineTimeScheme::RK4;
      else
        fail("option 'tScheme' = " + t[0] + " is not supported: allowed Euler, Heun, RK2, RK4 (MoorDyn's explicit "
             "one-step schemes); without the option IceBond's lines integrate with semi-implicit Euler");
    } else if (key == "CDSCALEIC" || key == "ICGENDYNAMIC") {
      out.ignoredOptions.push_back(name + " (IceBond relaxes the initial condition with its own settling damping; "
                                          "only the path to the equilibrium differs)");
    } else if (key == "DTOUT" || key == "WRITEUNITS" || key == "WRITELOG" || key == "ECHO" || key == "DISABLEOUTPUT" ||
               key == "DISABLEOUTTIME") {
      out.ignoredOptions.push_back(name + " (output only)");
    } else if (key == "INERTIALF" || key == "INERTIALF_RAMPTIME" || key == "INERTIALF_BODYID") {
      out.ignoredOptions.push_back(name + " (coupled bodies and rods only; there are none)");
    } else {
      fail("unknown option '" + name + "'; allowed: dtM, g, rho, WtrDpth, kBot, cBot, FrictionCoefficient, FricDamp, "
           "StatDynFricScale, dtIC, TmaxIC, threshIC (and, without effect here, CdScaleIC, dtOut, WriteUnits, "
           "writeLog, Echo, WaveKin = 0, Currents = 0)");
    }
  }

  MoorDynInput parse(std::istream& in) {
    MoorDynInput out;
    out.config.lines.clear();
    std::string raw;
    bool sawAnySection = false;
    while (std::getline(in, raw)) {
      ++m_lineNumber;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      const auto t = tokens(raw);
      if (t.empty()) continue;
      if (t[0].rfind("---", 0) == 0) {
        header(raw);
        sawAnySection = true;
        if (m_section == Section::Done) break;
        continue;
      }
      if (m_section == Section::FrontMatter || m_section == Section::Outputs) {
        if (m_section == Section::Outputs && upper(t[0]) == "END") m_section = Section::Done;
        continue;
      }
      if (m_section == Section::Done) continue;
      if (m_headerRowsLeft > 0) {
        --m_headerRowsLeft;
        continue;
      }
      switch (m_section) {
        case Section::LineTypes: lineType(t); break;
        case Section::Points: point(t); break;
        case Section::Lines: line(t); break;
        case Section::Failure: failure(t); break;
        case Section::Options: option(t, out); break;
        default: break;
      }
    }
    m_section = Section::Done;
    if (!sawAnySection) fail("no MoorDyn sections found (is this a MoorDyn file?)");
    if (m_lines.empty()) fail("no LINES entries; allowed: one or more lines from a Fixed to a Vessel point");
    // assemble the lines: anchor = Fixed point, fairlead = Vessel point
    double deepestAnchor = 0;
    for (const auto& l : m_lines) {
      m_lineNumber = l.fileLine;
      const auto type = m_types.find(l.type);
      if (type == m_types.end()) fail("line " + std::to_string(l.id) + " uses undefined line type '" + l.type + "'");
      const auto a = m_points.find(l.pointA), b = m_points.find(l.pointB);
      if (a == m_points.end() || b == m_points.end())
        fail("line " + std::to_string(l.id) + " attaches to an undefined point (" + std::to_string(l.pointA) + ", " +
             std::to_string(l.pointB) + ")");
      if (a->second.fixed == b->second.fixed)
        fail("line " + std::to_string(l.id) + " must run from a Fixed point to a Vessel point");
      MooringLineDefinition d;
      d.properties = type->second;
      d.unstretchedLength = l.length;
      d.segmentCount = l.segments;
      d.anchor = a->second.fixed ? a->second.position : b->second.position;
      d.fairlead = a->second.fixed ? b->second.position : a->second.position;
      deepestAnchor = std::min(deepestAnchor, d.anchor.z());
      const int fairleadPoint = a->second.fixed ? l.pointB : l.pointA;
      for (const auto& f : m_failures) {
        if (f.line != l.id) continue;
        m_lineNumber = f.fileLine;
        if (f.point != fairleadPoint)
          fail("failure of line " + std::to_string(l.id) + " at point " + std::to_string(f.point) +
               ": only failure at the line's Vessel (fairlead) point is supported; allowed: point " +
               std::to_string(fairleadPoint));
        d.failure.time = f.time;
        d.failure.tension = f.tension;
      }
      out.config.lines.push_back(d);
      out.lineTypeNames.push_back(l.type);
      out.lineIds.push_back(l.id);
    }
    for (const auto& f : m_failures) {
      if (std::none_of(m_lines.begin(), m_lines.end(), [&](const LineEntry& l) { return l.id == f.line; })) {
        m_lineNumber = f.fileLine;
        fail("failure names undefined line " + std::to_string(f.line));
      }
    }
    if (!m_depthGiven) out.config.environment.waterDepth = -deepestAnchor;
    return out;
  }

 private:
  struct FailureEntry {
    int point, line;
    double time, tension;
    int fileLine;
  };
  std::string m_source;
  int m_lineNumber = 0;
  Section m_section = Section::FrontMatter;
  int m_headerRowsLeft = 0;
  bool m_depthGiven = false;
  std::map<std::string, LineProperties> m_types;
  std::map<int, PointEntry> m_points;
  std::vector<LineEntry> m_lines;
  std::vector<FailureEntry> m_failures;
};

}  // namespace

MoorDynInput parseMoorDyn(std::istream& in, const std::string& sourceName) { return Parser(sourceName).parse(in); }

void writeMoorDyn(const MooringSystemConfig& c, std::ostream& out, const std::string& title) {
  c.validate();
  out.precision(17);  // read back bit for bit
  out << "--------------------- MoorDyn Input File ------------------------------------\n" << title << "\n";
  out << "----------------------- LINE TYPES ------------------------------------------\n"
      << "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx\n(name) (m) (kg/m) (N) (N-s/-) (-) (-) (-) (-) (-)\n";
  std::vector<std::string> names;
  std::vector<std::string> typeOfLine;
  for (const auto& l : c.lines) {
    std::string name = l.properties.name;
    for (auto& ch : name)
      if (std::isspace(static_cast<unsigned char>(ch))) ch = '_';
    typeOfLine.push_back(name);
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    names.push_back(name);
    const auto& p = l.properties;
    out << name << " " << p.diameter << " " << p.massPerLength << " " << p.axialStiffness << " "
        << (p.internalDampingRatio > 0 ? -p.internalDampingRatio : p.internalDamping) << " 0 "
        << p.normalDragCoefficient << " " << p.normalAddedMassCoefficient << " " << p.tangentialDragCoefficient << " "
        << p.tangentialAddedMassCoefficient << "\n";
  }
  out << "---------------------- POINTS --------------------------------\n"
      << "ID Attachment X Y Z Mass Volume CdA Ca\n(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n";
  const int n = static_cast<int>(c.lines.size());
  for (int i = 0; i < n; ++i) {
    const auto& a = c.lines[i].anchor;
    out << i + 1 << " Fixed " << a.x() << " " << a.y() << " " << a.z() << " 0 0 0 0\n";
  }
  for (int i = 0; i < n; ++i) {
    const auto& f = c.lines[i].fairlead;
    out << n + i + 1 << " Vessel " << f.x() << " " << f.y() << " " << f.z() << " 0 0 0 0\n";
  }
  out << "---------------------- LINES --------------------------------------\n"
      << "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n(#) (name) (#) (#) (m) (-) (-)\n";
  for (int i = 0; i < n; ++i)
    out << i + 1 << " " << typeOfLine[i] << " " << i + 1 << " " << n + i + 1 << " " << c.lines[i].unstretchedLength
        << " " << c.lines[i].segmentCount << " -\n";
  bool anyFailure = false;
  for (const auto& l : c.lines) anyFailure |= std::isfinite(l.failure.time) || std::isfinite(l.failure.tension);
  if (anyFailure) {
    out << "---------------------- FAILURE -----------------------------------\n"
        << "Point Line(s) FailTime FailTen\n(#) (#) (s) (N)\n";
    for (int i = 0; i < n; ++i) {
      const auto& f = c.lines[i].failure;
      if (!std::isfinite(f.time) && !std::isfinite(f.tension)) continue;
      out << n + i + 1 << " " << i + 1 << " " << (std::isfinite(f.time) ? f.time : 1e30) << " "
          << (std::isfinite(f.tension) ? f.tension : 1e30) << "\n";
    }
  }
  const auto& e = c.environment;
  out << "---------------------- OPTIONS -----------------------------------------\n";
  if (c.maximumLineTimeStep > 0) out << c.maximumLineTimeStep << " dtM - line time step (s)\n";
  if (c.timeScheme != LineTimeScheme::SymplecticEuler)  // (the default has no MoorDyn name: no line)
    out << lineTimeSchemeName(c.timeScheme) << " tScheme - time integrator\n";
  out << e.gravity << " g - gravity (m/s^2)\n"
      << e.waterDensity << " rho - water density (kg/m^3)\n"
      << e.waterDepth << " WtrDpth - water depth (m)\n"
      << e.seabedStiffness << " kBot - seabed stiffness (Pa/m)\n"
      << e.seabedDamping << " cBot - seabed damping (Pa-s/m)\n";
  if (e.seabedFrictionCoefficient > 0 && e.frictionModel == SeabedFrictionModel::MoorDynSaturatedDamping)
    out << e.seabedFrictionCoefficient << " FrictionCoefficient - seabed friction (-)\n"
        << e.frictionDamping << " FricDamp - friction damping (s/m)\n"
        << e.staticDynamicFrictionScale << " StatDynFricScale - (-)\n";
  out << "------------------------- OUTPUTS --------------------------------------------\n";
  for (int i = 0; i < n; ++i) out << "FairTen" << i + 1 << "\n";
  out << "END\n------------------------- need this line -------------------------------------\n";
}

MoorDynInput readMoorDynFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ParameterError("MoorDyn file '" + file.string() + "' cannot be opened");
  return parseMoorDyn(in, file.string());
}

}  // namespace icebond::mooring
