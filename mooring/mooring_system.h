#pragma once
// A spread mooring as a hull load (hydro/hull_load.h): fairlead kinematics in, fairlead forces out.
// Lines run from anchors fixed in the world to fairleads fixed in the hull frame. Two models:
// lumped-mass dynamic lines (LumpedMassLine, sub-stepped inside advance() with fairlead kinematics
// interpolated linearly between the start and end hull states), or the quasi-static analytic
// catenary at the current fairlead positions. Lines can fail at a time or above a top tension; a
// failed line's fairlead end is released (it keeps falling as a free line) and stops loading the hull.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hydro/hull_load.h"
#include "mooring/catenary.h"
#include "mooring/line_properties.h"
#include "mooring/lumped_mass_line.h"

namespace icebond::mooring {

using hydro::HullState;
using hydro::Matrix6d;
using hydro::Vector6d;

struct LineFailure {
  double time = std::numeric_limits<double>::infinity();     // fail at this time [s]
  double tension = std::numeric_limits<double>::infinity();  // fail once the top tension exceeds this [N]
};

struct MooringLineDefinition {
  LineProperties properties;
  double unstretchedLength = 100.0;                   // [m]
  int segmentCount = 20;                              // lumped-mass segments [-]
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();   // world frame [m]
  Eigen::Vector3d fairlead = Eigen::Vector3d::Zero(); // hull frame, relative to the reference point [m]
  LineFailure failure;

  // Checks the line against the environment with the hull at `pose`; `label` prefixes messages.
  void validate(const MooringEnvironment& environment, const Eigen::Isometry3d& pose, const std::string& label) const;
};

enum class MooringModel { LumpedMass, QuasiStaticCatenary };

struct MooringSystemConfig {
  MooringEnvironment environment;
  std::vector<MooringLineDefinition> lines;
  MooringModel model = MooringModel::LumpedMass;
  double maximumLineTimeStep = 0.0;           // cap on the line sub-step [s] (0: the stable step only)
  LineTimeScheme timeScheme = LineTimeScheme::SymplecticEuler;  // lumped-mass lines (a MoorDyn file's tScheme)
  double catenarySeabedFrictionCoefficient = 0.0;  // C_B of the quasi-static catenary [-]

  // Checks every parameter; fairleads are checked at `pose` (must lie above the seabed).
  void validate(const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity()) const;
};

struct LineFailureEvent {
  int line = 0;          // 0-based index
  double time = 0.0;     // [s]
  double tension = 0.0;  // top tension when it failed [N]
  std::string reason;    // "time" or "tension"
};

class MooringSystem : public hydro::HullLoad {
 public:
  // Builds the lines at rest on their analytic catenaries for the hull at `initialPose`.
  explicit MooringSystem(MooringSystemConfig config, const Eigen::Isometry3d& initialPose = Eigen::Isometry3d::Identity());

  // HullLoad
  std::string name() const override { return "mooring"; }
  Vector6d wrench(const HullState& state) override;
  // at rest: the analytic catenaries at the pose (the static shape of either line model)
  Vector6d restWrench(const HullState& atRest) const override { return staticWrench(atRest.pose); }
  void advance(const HullState& start, const HullState& end, double dt) override;
  std::vector<std::string> columns() const override;  // tension_line01_N ...
  std::vector<double> values() const override;

  // Statics on the analytic catenary (independent of the dynamic state; failed lines excluded).
  Vector6d staticWrench(const Eigen::Isometry3d& pose) const;  // [N, N m] about the reference point
  std::vector<CatenarySolution> staticSolutions(const Eigen::Isometry3d& pose) const;  // one per line
  // 6x6 stiffness -d(wrench)/d(pose) by central differences (rotations about world axes through the
  // reference point) [N/m, N, N m/rad].
  Matrix6d stiffness(const Eigen::Isometry3d& pose, double translationStep = 0.01, double rotationStep = 1e-4) const;

  // Relaxes the dynamic lines with fairleads held at `pose` for `duration` seconds with settling
  // damping `dampingRate` [1/s] (removed afterwards): the discrete lines then start at rest.
  // `progress`, when given, is called now and then with the fraction done (long relaxations print).
  void settle(const Eigen::Isometry3d& pose, double duration, double dampingRate,
              const std::function<void(double)>& progress = {});

  int lineCount() const { return static_cast<int>(m_config.lines.size()); }
  const MooringSystemConfig& config() const { return m_config; }
  const LumpedMassLine& line(int index) const { return m_lines[index]; }
  double topTension(int index) const { return m_topTension[index]; }  // last evaluated [N] (0 once failed)
  bool failed(int index) const { return m_failed[index] != 0; }
  const std::vector<LineFailureEvent>& failureEvents() const { return m_events; }
  // Fails line `index` now (its fairlead end is released).
  void failLine(int index, double time, const std::string& reason);
  double lineTimeStep() const { return m_lineTimeStep; }  // sub-step used by advance() [s]
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;
  Eigen::Vector3d fairleadWorld(int index, const Eigen::Isometry3d& pose) const;
  CatenaryLine catenaryLine(int index) const;
  // Line `index` as a polyline (world) with the tension at each point, for pictures: the lumped-mass
  // nodes (tension: mean of the adjacent segments' axial springs), or the quasi-static catenary at the
  // last pose sampled at `catenaryPoints` arc lengths. A failed quasi-static line has no points.
  void linePolyline(int index, std::vector<Eigen::Vector3d>& points, std::vector<double>& tension,
                    int catenaryPoints = 41) const;

 private:
  Eigen::Vector3d fairleadVelocity(int index, const HullState& state) const;
  void checkFailures(double time);

  MooringSystemConfig m_config;
  std::vector<LumpedMassLine> m_lines;
  std::vector<double> m_topTension;   // (lines) [N]
  std::vector<char> m_failed;         // (lines)
  std::vector<LineFailureEvent> m_events;
  double m_lineTimeStep = 0.0;        // [s]
  Eigen::Isometry3d m_lastPose = Eigen::Isometry3d::Identity();
};

}  // namespace icebond::mooring
