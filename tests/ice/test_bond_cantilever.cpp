// A bonded 3-layer cantilever (ice/ice_sheet.h + ice/bond_system.h) under a tip load, against
// Euler–Bernoulli with the lattice's own effective axial stiffness:
//   EA_eff  from a held axial stretch of the same beam (same clamp),
//   EI_eff  = EA_eff <z^2> (the axial stiffness spread over the particle centres of the section)
//             + the bending stiffness of the bonds' own moments under a uniform curvature,
//   w_tip   = P L^3 / (3 EI_eff).
// Static solutions by dynamic relaxation (a smooth load ramp plus mass-proportional damping that
// vanishes at rest). Tolerance and its reasons: see the test body.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tests/test_support.h"
#include "ice/bond_system.h"
#include "ice/ice_sheet.h"
#include "ice/particle_system.h"

using namespace icebond::ice;

// These systems have at most a few hundred particles: one thread inside each test.
using icebond::testing::OneThread;

namespace {

// External tip load (ramped) and mass-proportional relaxation damping.
class TipLoad : public ParticleInteraction {
 public:
  std::vector<std::uint32_t> tip;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();  // [N]
  double rampTime = 1.0;                            // [s]
  double damping = 20.0;                            // [1/s], about critical for the first mode (~10 rad/s)
  double time = 0.0;
  void addForces(ParticleSystem& ps, double dt) override {
    auto& st = ps.store();
    const double s = time >= rampTime ? 1.0 : 0.5 * (1.0 - std::cos(M_PI * time / rampTime));
    for (std::uint32_t p : tip) st.force[p] += s * total / double(tip.size());
    for (std::size_t p = 0; p < st.size(); ++p) st.force[p] -= damping * st.mass[p] * st.velocity[p];
    time += dt;
  }
};

struct CantileverResult {
  double tipReaction = 0.0;         // axial reaction on the moved tip group (prescribed stretch) [N]
  Eigen::Vector3d tipDisplacement;  // mean over the loaded particles [m]
  Eigen::Vector3d tipDisplacementEarly = Eigen::Vector3d::Zero();  // the same at 3/4 of the run [m]
  double length = 0.0;              // clamp edge to the load centroid [m]
  double meanZ2 = 0.0;              // <(z - zc)^2> over the section's particles [m^2]
  double residualSpeed = 0.0;       // max |v| at the end [m/s]
  double coupleStiffness = 0.0;     // bending stiffness of the bonds' own moments, per metre of beam [N m^2]
};

// load: tip force [N]; stretch > 0: instead, the tip group is held and moved by stretch along x [m].
CantileverResult runCantilever(const Eigen::Vector3d& load, double stretch, int layers, int rows, int perRow, int steps,
                               double dt) {
  ParticleSystemConfig cfg;
  cfg.gravity = Eigen::Vector3d::Zero();
  ParticleSystem ps(cfg);
  auto bonds = std::make_shared<BondSystem>(BondSystemConfig{nullptr, NormalStressMeasure::TensionOnly, false});
  IceSheetSpec spec;
  spec.thickness = 2.0;
  spec.layers = layers;
  spec.rows = rows;
  spec.perRow = perRow;
  spec.floating = false;
  spec.bond.dampingRatio = 0.3;  // damps the high modes; the static answer does not depend on it
  const IceSheetInfo info = buildIceSheet(ps, *bonds, spec);
  auto tipLoad = std::make_shared<TipLoad>();
  ps.addInteraction(bonds);
  ps.addInteraction(tipLoad);
  auto& st = ps.store();
  const double d = info.diameter;
  double xmin = 1e300, xmax = -1e300, zc = 0;
  for (const auto& x : st.position) {
    xmin = std::min(xmin, x.x());
    xmax = std::max(xmax, x.x());
    zc += x.z() / double(st.size());
  }
  // clamp: particles within 2 D of the root; load: the last column (within D/2 of the far end)
  const double clampX = xmin + 2.0 * d;
  double clampEdge = -1e300, loadX = 0, tipEdge = 1e300;
  CantileverResult r;
  for (std::size_t p = 0; p < st.size(); ++p) {
    if (st.position[p].x() < clampX) {
      st.flags[p] = kParticleFixed;
      clampEdge = std::max(clampEdge, st.position[p].x());
    } else if (st.position[p].x() > xmax - (stretch > 0 ? 2.0 : 0.5) * d) {
      tipLoad->tip.push_back(std::uint32_t(p));
      loadX += st.position[p].x();
      tipEdge = std::min(tipEdge, st.position[p].x());
    }
    r.meanZ2 += (st.position[p].z() - zc) * (st.position[p].z() - zc) / double(st.size());
  }
  loadX /= double(tipLoad->tip.size());
  clampEdge += 0.25 * d;  // the fixed particles' outer face is D/2 on, their bonds' centres D/2 on: take the middle
  // bending: clamp edge to the load centroid; stretch: between the two held groups' edges
  r.length = stretch > 0 ? (tipEdge - 0.25 * d) - clampEdge : loadX - clampEdge;
  std::vector<Eigen::Vector3d> x0 = st.position;
  // bending stiffness carried by the bonds' moments under a uniform curvature kappa about y: each bond
  // sees a relative rotation kappa dx about y, split into bending (kn I) and twist (ks J) about its axis
  {
    const BondStore& b = bonds->bonds();
    double sum = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const std::uint32_t i = b.first[k], j = b.second[k];
      const BondSection sec = bondSection(st.radius[i], st.radius[j], 1.0);
      const BondStiffness bs = bondStiffness(sec, spec.bond.youngsModulus, spec.bond.poissonRatio, st.radius[i], st.radius[j]);
      const Eigen::Vector3d n = b.normal[k];
      const double dx = (st.position[j] - st.position[i]).x();
      sum += (bs.bend * (1.0 - n.y() * n.y()) + bs.twist * n.y() * n.y()) * dx * dx;
    }
    r.coupleStiffness = sum / (xmax - xmin + d);
  }
  tipLoad->total = load;
  tipLoad->rampTime = 0.4;  // [s] smooth ramp, then hold
  if (stretch > 0)
    for (std::uint32_t p : tipLoad->tip) st.flags[p] = kParticleFixed;
  for (int s = 0; s < steps; ++s) {
    if (stretch > 0) {
      const double t = (s + 1) * dt;
      const double ramp = t >= tipLoad->rampTime ? 1.0 : 0.5 * (1.0 - std::cos(M_PI * t / tipLoad->rampTime));
      for (std::uint32_t p : tipLoad->tip) st.position[p].x() = x0[p].x() + ramp * stretch;
    }
    ps.computeForces(dt);
    ps.integrate(dt);
    ps.commit((s + 1) * dt);
    if (s + 1 == 3 * steps / 4)
      for (std::uint32_t p : tipLoad->tip)
        r.tipDisplacementEarly += (st.position[p] - x0[p]) / double(tipLoad->tip.size());
  }
  if (stretch > 0) {
    // reaction = minus the sum of the lattice forces on the held group (the test load is zero)
    for (std::uint32_t p : tipLoad->tip) r.tipReaction -= st.force[p].x();
  }
  r.tipDisplacement.setZero();
  for (std::uint32_t p : tipLoad->tip) r.tipDisplacement += (st.position[p] - x0[p]) / double(tipLoad->tip.size());
  for (const auto& v : st.velocity) r.residualSpeed = std::max(r.residualSpeed, v.norm());
  return r;
}

}  // namespace

TEST(BondCantilever, TipDeflectionAgreesWithEulerBernoulliOnTheLatticeModulus) {
  const OneThread oneThread;
  const double push = 1e4;  // [N]
  // the paper's section is 4 rows x 3 layers; 2 rows keep the test short (same layering, same bonds)
  const int L = 3, R = 2, N = 30, S = 32000;  // layers, rows, per row, steps (1.1 s: 0.4 s ramp, 0.7 s hold)
  const double DT = 3.5e-5;  // [s]; stable for this 2-row beam (the 12-bond lattice needs <= 2.5e-5 s)
  const double stretch = 1e-4;  // [m]
  const CantileverResult axial = runCantilever(Eigen::Vector3d::Zero(), stretch, L, R, N, S, DT);
  const CantileverResult bend = runCantilever({0, 0, -push}, 0.0, L, R, N, S, DT);
  const double eaEff = axial.tipReaction * axial.length / stretch;  // [N]
  const double eiEff = eaEff * bend.meanZ2 + bend.coupleStiffness;       // [N m^2]
  const double euler = push * std::pow(bend.length, 3) / (3.0 * eiEff);
  const double measured = -bend.tipDisplacement.z();
  const double ratio = measured / euler;
  // E_eff of the lattice relative to the material E, for the record (section b x h of 2 rows x 3 layers)
  const double d = sheetParticleDiameter(2.0, 3);
  const double area = 2.0 * d * (1.0 + std::sqrt(3.0) / 2.0);
  RecordProperty("E_eff_Pa", std::to_string(eaEff / area));
  RecordProperty("tip_ratio", std::to_string(ratio));
  std::printf("cantilever: L = %.3f m, EA_eff = %.4e N (E_eff on the 2x3 box section %.3f GPa), <z^2> = %.4f m^2,\n"
              "  tip deflection %.5e m vs Euler-Bernoulli %.5e m: ratio %.4f\n",
              bend.length, eaEff, eaEff / area * 1e-9, bend.meanZ2, measured, euler, ratio);
  std::printf("  tip deflection at 3/4 of the run %.5e m\n", -bend.tipDisplacementEarly.z());
  std::printf("  EI_eff = EA_eff <z^2> %.4e + bond moments %.4e N m^2\n", eaEff * bend.meanZ2, bend.coupleStiffness);
  std::printf("  axial tip displacement (%.4e %.4e %.4e) m, residual speeds %.3e %.3e m/s\n", axial.tipDisplacement.x(),
              axial.tipDisplacement.y(), axial.tipDisplacement.z(), axial.residualSpeed, bend.residualSpeed);
  // Reference: Euler–Bernoulli w = P L^3 / (3 EI_eff) with EI_eff = EA_eff <z^2> (axial stiffness of
  // the lattice, measured by a held stretch of the same beam, spread over the particle centres) plus
  // the bending stiffness of the bonds' own moments (kn I, ks J under a uniform curvature). Measured
  // ratio 0.891 (0.892 with dt = 2.5e-5 s and 40000 or 80000 steps). Band [0.85, 1.02]:
  //  - below 1: EI_eff leaves out the shear springs' share under a curvature gradient and the
  //    particle-scale Cosserat coupling, which only stiffen the beam (~10 % for 3 layers);
  //  - the discrete clamp's length is uncertain by ~D/4 of 21 m (L^3: +-3.5 %);
  //  - Timoshenko shear deflection, 3 EI / (kappa G A L^2) ~ 1 % at L/h ~ 11, softens it.
  // A wrong bond law (a missing or doubled mode, a sign) moves the ratio far outside this band.
  EXPECT_GT(ratio, 0.85);
  EXPECT_LT(ratio, 1.02);
  // converged: the static answer is already there before the end of the hold
  EXPECT_LT(std::abs(bend.tipDisplacementEarly.z() / bend.tipDisplacement.z() - 1.0), 1e-2);
}
