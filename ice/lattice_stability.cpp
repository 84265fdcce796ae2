#include "ice/lattice_stability.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "ice/bond_system.h"
#include "ice/particle_system.h"
#include "common/validation.h"

namespace icebond::ice {

namespace {

// One link of K (a bond or a contact): i -> j along n, arms a_i, a_j to the link centre, and the
// stiffness (or damping) of the relative displacement d (along n / across) and rotation dr.
struct Link {
  std::uint32_t i = 0, j = 0;
  Eigen::Vector3d n = Eigen::Vector3d::UnitX();
  double armI = 0.0, armJ = 0.0;  // [m]
  double axial = 0.0, lateral = 0.0;  // Kt = axial n n^T + lateral (1 - n n^T) [N/m]
  double twist = 0.0, bend = 0.0;     // Kr = twist n n^T + bend (1 - n n^T) [N m/rad]
};

// Calls f(link) for every intact bond (stiffness, or with `damping` the viscous coefficients) and,
// with includeContacts, every pair of the neighbour list that overlaps now (Hertz tangent stiffness).
template <class F>
std::size_t forEachLink(const ParticleSystem& system, const BondSystem& bonds, bool includeContacts, bool damping,
                        F&& f) {
  const ParticleStore& st = system.store();
  const PeriodicBox& box = system.config().periodic;
  const BondStore& B = bonds.bonds();
  Link l;
  for (std::size_t b = 0; b < B.size(); ++b) {
    if (B.status[b] == BondStatus::Broken) continue;
    l.i = B.first[b];
    l.j = B.second[b];
    const Eigen::Vector3d d = box.minimumImage(st.position[l.j] - st.position[l.i]);
    const double length = d.norm();
    l.n = d / length;
    const double ri = st.radius[l.i], rj = st.radius[l.j];
    l.armI = length * ri / (ri + rj);  // as in advanceParallelBond
    l.armJ = length - l.armI;
    if (damping) {
      const BondDamping& c = B.damping(b);
      l.axial = c.normal;
      l.lateral = c.shear;
      l.twist = c.twist;
      l.bend = c.bend;
    } else {
      const BondStiffness& k = B.stiffness(b);
      l.axial = k.normal;
      l.lateral = k.shear;
      l.twist = k.twist;
      l.bend = k.bend;
    }
    f(l);
  }
  std::size_t contacts = 0;
  if (!includeContacts || damping) return contacts;
  const NeighborList& nl = system.neighbors();
  const auto& rowStart = nl.rowStart();
  const auto& partner = nl.partner();
  if (rowStart.size() != st.size() + 1) return contacts;  // no neighbour build for this particle set yet
  l.twist = l.bend = 0.0;
  for (std::uint32_t i = 0; i < st.size(); ++i)
    for (std::uint32_t k = rowStart[i]; k < rowStart[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const Eigen::Vector3d d = box.minimumImage(st.position[j] - st.position[i]);
      const double ri = st.radius[i], rj = st.radius[j];
      const double dist = d.norm();
      const double overlap = ri + rj - dist;
      if (overlap <= 0.0) continue;
      const HertzPairMaterial& pm = system.pairMaterial(st.material[i], st.material[j]);
      const double root = std::sqrt(ri * rj / (ri + rj) * overlap);  // sqrt(R* delta)
      l.i = i;
      l.j = j;
      l.n = d / dist;
      l.armI = ri - 0.5 * overlap;  // contact point halfway into the overlap (ice/pair_batch.cpp)
      l.armJ = rj - 0.5 * overlap;
      l.axial = 2.0 * pm.effectiveYoung * root;   // Sn = dFn/ddelta of Fn = (4/3) Y* sqrt(R*) delta^1.5
      l.lateral = 8.0 * pm.effectiveShear * root;  // St (Mindlin, no slip)
      f(l);
      ++contacts;
    }
  return contacts;
}

// Relative displacement and rotation of a link for the DOF vector x, each particle's translation
// scaled by st[p] and rotation by sr[p] (null: 1).
struct LinkStrain {
  Eigen::Vector3d d, dr;
};
inline LinkStrain linkStrain(const Link& l, const double* x, const double* st, const double* sr) {
  const double* xi = x + 6 * std::size_t(l.i);
  const double* xj = x + 6 * std::size_t(l.j);
  const double ti = st ? st[l.i] : 1.0, tj = st ? st[l.j] : 1.0;
  const double qi = sr ? sr[l.i] : 1.0, qj = sr ? sr[l.j] : 1.0;
  const Eigen::Vector3d ui = ti * Eigen::Vector3d(xi[0], xi[1], xi[2]);
  const Eigen::Vector3d uj = tj * Eigen::Vector3d(xj[0], xj[1], xj[2]);
  const Eigen::Vector3d thi = qi * Eigen::Vector3d(xi[3], xi[4], xi[5]);
  const Eigen::Vector3d thj = qj * Eigen::Vector3d(xj[3], xj[4], xj[5]);
  return {uj - ui + l.n.cross(l.armI * thi + l.armJ * thj), thj - thi};
}
inline Eigen::Vector3d axialLateral(const Eigen::Vector3d& n, double axial, double lateral, const Eigen::Vector3d& v) {
  const double along = n.dot(v);
  return lateral * v + (axial - lateral) * along * n;
}

// y += S K S x (S = diag(st, sr) per particle; null: identity).
void applyScaled(const ParticleSystem& system, const BondSystem& bonds, bool includeContacts, bool damping,
                 const double* x, double* y, const double* st, const double* sr, std::size_t* contacts = nullptr) {
  const std::size_t c = forEachLink(system, bonds, includeContacts, damping, [&](const Link& l) {
    const LinkStrain s = linkStrain(l, x, st, sr);
    const Eigen::Vector3d f = axialLateral(l.n, l.axial, l.lateral, s.d);  // Kt d (minus the force on j)
    const Eigen::Vector3d m = axialLateral(l.n, l.twist, l.bend, s.dr);    // Kr dr (minus the moment on j)
    // B^T (f, m): d depends on uj (+1), ui (-1), theta_i (a_i n x .), theta_j (a_j n x .)
    const Eigen::Vector3d nf = l.n.cross(f);
    const Eigen::Vector3d gi = -l.armI * nf - m, gj = -l.armJ * nf + m;
    double* yi = y + 6 * std::size_t(l.i);
    double* yj = y + 6 * std::size_t(l.j);
    const double ti = st ? st[l.i] : 1.0, tj = st ? st[l.j] : 1.0;
    const double qi = sr ? sr[l.i] : 1.0, qj = sr ? sr[l.j] : 1.0;
    for (int a = 0; a < 3; ++a) {
      yi[a] -= ti * f[a];
      yj[a] += tj * f[a];
      yi[3 + a] += qi * gi[a];
      yj[3 + a] += qj * gj[a];
    }
  });
  if (contacts) *contacts = c;
}

// x^T S C S x for the bond damping.
double dampingQuadraticForm(const ParticleSystem& system, const BondSystem& bonds, const double* x, const double* st,
                            const double* sr) {
  double q = 0.0;
  forEachLink(system, bonds, false, true, [&](const Link& l) {
    const LinkStrain s = linkStrain(l, x, st, sr);
    q += s.d.dot(axialLateral(l.n, l.axial, l.lateral, s.d)) + s.dr.dot(axialLateral(l.n, l.twist, l.bend, s.dr));
  });
  return q;
}

// splitmix64: the start vector, identical on every platform
double uniformSigned(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-52 - 1.0;  // [-1, 1)
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// The Lanczos recurrence on A = S K S with two vectors: q (current) and v (previous, overwritten by
// the next). `visit(k, q)` sees every Lanczos vector q_k; `stop(k, alpha, beta)` after each step
// decides whether to go on. Deterministic: a second run with the same inputs repeats the first bitwise.
template <class Visit, class Stop>
void lanczos(const ParticleSystem& system, const BondSystem& bonds, bool includeContacts,
             const std::vector<double>& st, const std::vector<double>& sr, std::uint64_t seed, int maxIterations,
             Visit&& visit, Stop&& stop) {
  const std::size_t n = 6 * st.size();
  std::vector<double> q(n, 0.0), v(n, 0.0);
  std::uint64_t state = seed;
  for (std::size_t p = 0; p < st.size(); ++p)
    for (int a = 0; a < 6; ++a) {
      const double r = uniformSigned(state);
      q[6 * p + a] = (a < 3 ? st[p] : sr[p]) != 0.0 ? r : 0.0;  // free DOFs only
    }
  const double norm0 = std::sqrt(dot(q, q));
  if (norm0 == 0.0) return;
  for (double& x : q) x /= norm0;
  double beta = 0.0;
  for (int k = 0; k < maxIterations; ++k) {
    visit(k, q);
    // v <- A q - beta v - alpha q
    for (double& x : v) x *= -beta;
    applyScaled(system, bonds, includeContacts, false, q.data(), v.data(), st.data(), sr.data());
    const double alpha = dot(q, v);
    for (std::size_t a = 0; a < n; ++a) v[a] -= alpha * q[a];
    beta = std::sqrt(dot(v, v));
    if (stop(k, alpha, beta)) return;
    for (double& x : v) x /= beta;
    q.swap(v);
  }
}

}  // namespace

void applyLatticeStiffness(const ParticleSystem& system, const BondSystem& bonds, bool includeContacts,
                           const std::vector<double>& x, std::vector<double>& y) {
  y.assign(6 * system.store().size(), 0.0);
  if (x.size() != y.size()) throw ParameterError("applyLatticeStiffness: x must have 6 entries per particle");
  applyScaled(system, bonds, includeContacts, false, x.data(), y.data(), nullptr, nullptr);
}

void applyLatticeDamping(const ParticleSystem& system, const BondSystem& bonds, const std::vector<double>& x,
                         std::vector<double>& y) {
  y.assign(6 * system.store().size(), 0.0);
  if (x.size() != y.size()) throw ParameterError("applyLatticeDamping: x must have 6 entries per particle");
  applyScaled(system, bonds, false, true, x.data(), y.data(), nullptr, nullptr);
}

LatticeStability latticeStabilityLimit(const ParticleSystem& system, const BondSystem& bonds,
                                       const LatticeStabilityOptions& options) {
  requireRange("lattice stability tolerance", options.tolerance, 0.0, false, 0.1, true);
  requireRange("lattice stability iterations", options.maxIterations, 1, true, 1000000, true);
  LatticeStability out;
  const ParticleStore& ps = system.store();
  // S = M^-1/2 on the integrated DOFs, 0 elsewhere
  std::vector<double> st(ps.size(), 0.0), sr(ps.size(), 0.0);
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const std::uint8_t fl = ps.flags[p];
    if (fl & (kParticleFixed | kParticlePrescribed)) continue;
    st[p] = std::sqrt(ps.inverseMass[p]);
    out.degreesOfFreedom += 3;
    if (fl & kParticleNoRotation) continue;
    sr[p] = std::sqrt(ps.inverseInertia[p]);
    out.degreesOfFreedom += 3;
  }
  {
    std::size_t links = 0;
    out.contacts = forEachLink(system, bonds, options.includeContacts, false, [&](const Link&) { ++links; });
    out.bonds = links - out.contacts;
  }
  if (out.degreesOfFreedom == 0 || out.bonds + out.contacts == 0) {
    out.converged = true;
    return out;
  }

  // Lanczos: the top eigenpair of the tridiagonal T_k, checked at a spacing that grows with k
  std::vector<double> alphas, betas;
  Eigen::VectorXd ritzVector;  // top eigenvector of T at the stop
  double theta = 0.0, residual = 0.0;
  auto topOfT = [&](int size) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
    const Eigen::VectorXd diag = Eigen::Map<const Eigen::VectorXd>(alphas.data(), size);
    const Eigen::VectorXd sub = Eigen::Map<const Eigen::VectorXd>(betas.data(), size - 1);
    es.computeFromTridiagonal(diag, sub, Eigen::ComputeEigenvectors);
    theta = es.eigenvalues()(size - 1);
    ritzVector = es.eigenvectors().col(size - 1);
    residual = std::abs(betas[size - 1] * ritzVector(size - 1));
  };
  int nextCheck = 1;
  lanczos(system, bonds, options.includeContacts, st, sr, options.seed, options.maxIterations,
          [](int, const std::vector<double>&) {},
          [&](int k, double alpha, double beta) {
            alphas.push_back(alpha);
            betas.push_back(beta);
            const int size = k + 1;
            const bool invariant = beta <= 1e-14 * std::abs(alpha) || beta == 0.0;
            if (size < nextCheck && !invariant && size < options.maxIterations) return false;
            nextCheck = size + 1 + size / 20;
            topOfT(size);
            out.iterations = size;
            out.converged = invariant || residual <= options.tolerance * theta;
            return out.converged;
          });
  out.lambdaMax = theta;
  out.residual = residual;
  out.criticalStep = theta > 0.0 ? 2.0 / std::sqrt(theta) : std::numeric_limits<double>::infinity();
  out.dampedCriticalStep = out.criticalStep;

  // damping ratio of the top mode: the Ritz vector y = sum s_k q_k from a repeat of the recurrence
  bool damped = false;
  for (const BondType& t : bonds.bonds().types) damped = damped || t.dampingRatio > 0.0;
  if (options.estimateDamping && damped && theta > 0.0) {
    std::vector<double> y(6 * ps.size(), 0.0);
    const int size = out.iterations;
    lanczos(
        system, bonds, options.includeContacts, st, sr, options.seed, size,
        [&](int k, const std::vector<double>& q) {
          const double s = ritzVector(k);
          for (std::size_t a = 0; a < y.size(); ++a) y[a] += s * q[a];
        },
        [&](int k, double, double) { return k + 1 >= size; });
    const double omega = std::sqrt(theta);
    const double yy = dot(y, y);
    out.modeDampingRatio = dampingQuadraticForm(system, bonds, y.data(), st.data(), sr.data()) / (2.0 * omega * yy);
    const double z = out.modeDampingRatio;
    out.dampedCriticalStep = out.criticalStep * (std::sqrt(1.0 + z * z) - z);
  }
  return out;
}

double stableLatticeTimeStep(const ParticleSystem& system, const BondSystem& bonds, double fraction,
                             const LatticeStabilityOptions& options) {
  requireRange("stable step fraction", fraction, 0.0, false, 1.0, true);
  return fraction * latticeStabilityLimit(system, bonds, options).dampedCriticalStep;
}

}  // namespace icebond::ice
