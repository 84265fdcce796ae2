#pragma once
// Lumped-mass mooring line after Hall & Goupee 2015 (Ocean Eng. 104:590-603) and MoorDyn v2: N
// segments of equal unstretched length l between N+1 nodes, node 0 at end A (anchor), node N at end
// B (fairlead).
//   segment i (nodes i, i+1): tension-only axial spring T = EA (l*/l - 1) for l* > l plus internal
//     damping BA * (dl*/dt)/l, both along the segment;
//   node i: mass m_i = massPerLength * l_i (l_i = half of each adjacent segment), submerged weight,
//     added mass rho V_i [Ca_n (I - q q^T) + Ca_t q q^T], Morison drag 1/2 rho Cd_n d l_i |u_p| u_p
//     (normal) and 1/2 rho Cd_t pi d l_i |u_q| u_q (tangential) on the velocity relative to the
//     current, q the node tangent (direction from node i-1 to node i+1);
//   seabed: vertical spring-damper ((z_b - z) k_b - v_z c_b) d l_i below the seabed, friction
//     (SeabedFrictionModel) on the horizontal velocity.
// Time integration: semi-implicit (symplectic) Euler, v += a dt, x += v dt, by default; or one of
// MoorDyn v2's explicit schemes (a file's tScheme: Euler, Heun, RK2, RK4) on the state (x, v). Each is
// stable for dt below stableTimeStep() (docs/mooring.md). All arrays are allocated at construction; a
// step allocates nothing.
#include <Eigen/Core>
#include <vector>

#include "common/state_stream.h"

#include "mooring/line_properties.h"

namespace icebond::mooring {

enum class LineEnd { A = 0, B = 1 };  // A: node 0 (anchor end), B: node N (fairlead end)

enum class EndCondition {
  Fixed,      // does not move
  Kinematic,  // position and velocity prescribed (setEndKinematics), e.g. a fairlead on a hull
  Free,       // integrated like an inner node, with an optional external force (a broken line's end)
};

// The line's time scheme. SymplecticEuler is IceBond's own (not one of MoorDyn's); the others are
// MoorDyn v2's tScheme values of the same names: forward Euler, Heun's predictor-corrector, the
// midpoint Runge-Kutta (RK2, MoorDyn's default) and the classical RK4.
enum class LineTimeScheme { SymplecticEuler, Euler, Heun, RK2, RK4 };
const char* lineTimeSchemeName(LineTimeScheme scheme);

class LumpedMassLine {
 public:
  LumpedMassLine(const LineProperties& properties, const MooringEnvironment& environment, double unstretchedLength,
                 int segmentCount);

  int segmentCount() const { return m_segmentCount; }
  int nodeCount() const { return m_segmentCount + 1; }
  double unstretchedLength() const { return m_unstretchedLength; }
  const LineProperties& properties() const { return m_properties; }
  const MooringEnvironment& environment() const { return m_environment; }

  // Sets every node position (size nodeCount()), zero velocities, forgets seabed stick points.
  void setShape(const std::vector<Eigen::Vector3d>& positions);
  // Places the nodes on the analytic elastic catenary (frictionless seabed if the anchor is on it)
  // between `anchor` (end A) and `fairlead` (end B), zero velocity.
  void setCatenaryShape(const Eigen::Vector3d& anchor, const Eigen::Vector3d& fairlead);

  void setEndCondition(LineEnd end, EndCondition condition);
  EndCondition endCondition(LineEnd end) const { return m_endCondition[static_cast<int>(end)]; }
  // Kinematic ends: position [m] and velocity [m/s] at the current time.
  void setEndKinematics(LineEnd end, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity);
  // Free ends: an external force on the end node [N].
  void setEndExternalForce(LineEnd end, const Eigen::Vector3d& force);
  // Kinematic end `end` moving linearly from (p0, v0) to (p1, v1) over the next step: the Runge-Kutta
  // stages see it at their own times, and the step ends at (p1, v1). (Symplectic Euler uses the
  // kinematics at the step's start, as setEndKinematics() leaves them.)
  void setEndPath(LineEnd end, const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                  const Eigen::Vector3d& v1);
  void setTimeScheme(LineTimeScheme scheme) { m_scheme = scheme; }
  LineTimeScheme timeScheme() const { return m_scheme; }
  // Mass-proportional damping -rate * m * v on every node, for settling to rest only [1/s].
  void setSettlingDampingRate(double rate);

  // Evaluates all forces at the current state (a step does this itself).
  void computeForces();
  // computeForces() unless the forces already belong to the current state (nothing moved or was
  // set since the last evaluation).
  void updateForces() {
    if (!m_forcesCurrent) computeForces();
  }
  // Advances free nodes by dt (forces at the start of the step, reused if current); kinematic ends keep
  // the kinematics last set. Throws std::runtime_error if a node position becomes non-finite.
  void step(double dt);
  // Largest stable step of the scheme for this line, with a safety factor 0.5 [s].
  double stableTimeStep() const;

  // After computeForces()/step(): the force the line exerts on whatever holds end `end` (tension,
  // internal damping, and the end node's share of weight, drag and seabed force) [N].
  Eigen::Vector3d endForce(LineEnd end) const;
  double segmentTension(int segment) const { return m_segmentTension[segment]; }  // axial spring [N]
  const Eigen::Vector3d& nodePosition(int node) const { return m_position[node]; }
  const Eigen::Vector3d& nodeVelocity(int node) const { return m_velocity[node]; }
  double nodeMass(int node) const { return m_nodeMass[node]; }
  double seabedNormalForce(int node) const { return m_seabedNormalForce[node]; }  // [N]
  // Kinetic energy of the line (structural mass) [J].
  double kineticEnergy() const;
  // Checkpoint: node states, seabed stick points, end conditions and kinematics, and the forces of
  // the last evaluation (a step reuses them when they are current).
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  int endNode(LineEnd end) const { return end == LineEnd::A ? 0 : m_segmentCount; }
  // acceleration of integrated node i from the current forces (the closed-form inverse mass matrix)
  Eigen::Vector3d acceleration(int i) const;
  void stepRungeKutta(double dt);
  // one stage: the state x0 + h kx, v0 + h kv (integrated nodes), kinematic ends at fraction c of the
  // step; its derivative into (kx, kv) of `stage`
  void evaluateStage(double h, int from, double c, int stage);
  bool isIntegrated(int node) const;

  // constant model
  LineProperties m_properties;
  MooringEnvironment m_environment;
  double m_unstretchedLength;               // [m]
  int m_segmentCount;
  double m_segmentLength;                   // l [m]
  double m_internalDamping;                 // BA [N s]
  double m_submergedWeightPerLength;        // [N/m]
  std::vector<double> m_nodeMass;           // structural mass (N+1) [kg]
  std::vector<double> m_nodeLength;         // length attributed to each node (N+1) [m]
  EndCondition m_endCondition[2] = {EndCondition::Fixed, EndCondition::Kinematic};
  Eigen::Vector3d m_endExternalForce[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // [N]
  double m_settlingDampingRate = 0.0;       // [1/s]
  LineTimeScheme m_scheme = LineTimeScheme::SymplecticEuler;
  bool m_hasPath[2] = {false, false};       // setEndPath given for the next step
  Eigen::Vector3d m_pathStart[2][2], m_pathEnd[2][2];  // [end][position, velocity]
  bool m_forcesCurrent = false;             // the force arrays belong to the current state

  // state
  std::vector<Eigen::Vector3d> m_position;  // node positions (N+1) [m]
  std::vector<Eigen::Vector3d> m_velocity;  // node velocities (N+1) [m/s]
  std::vector<Eigen::Vector2d> m_stickPoint;  // seabed stick anchor per node (N+1) [m]
  std::vector<char> m_onSeabed;             // node in seabed contact at the last evaluation (N+1)

  // forces (filled by computeForces)
  std::vector<Eigen::Vector3d> m_segmentForce;  // (T + damping) along the segment, acting on node i (N) [N]
  std::vector<double> m_segmentTension;         // spring tension (N) [N]
  std::vector<Eigen::Vector3d> m_tangent;       // node unit tangents (N+1)
  std::vector<Eigen::Vector3d> m_force;         // net force per node (N+1) [N]
  std::vector<double> m_seabedNormalForce;      // (N+1) [N]

  // Runge-Kutta scratch (N+1 each): the step's start, and up to four stage derivatives
  std::vector<Eigen::Vector3d> m_x0, m_v0, m_kx[4], m_kv[4];
};

}  // namespace icebond::mooring
