#include "scenes/impact_scene.h"

#include <sstream>

#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>

#include <cmath>
#include <memory>
#include <optional>

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/ice_world.h"
#include "runtime/output.h"
#include "runtime/scene_common.h"

namespace icebond::scenes {

ImpactResult runImpact(const ImpactSetup& s, const std::string& csvPath, int vtkEvery, const std::string& vtkDir) {
  requirePositive("radius", s.radius);
  requirePositive("speed", s.approachSpeed);
  requirePositive("dt", s.timeStep);
  btx::IceWorldConfig wc;
  wc.timeStep = s.timeStep;
  wc.particles.gravity = Eigen::Vector3d(0, 0, -s.gravity);
  wc.particles.restitutionModel = s.restitutionModel;
  wc.particles.skin = 0.05 * s.radius;
  btx::IceWorld world(wc);
  auto& ps = world.particles();
  ps.setMaterial(0, s.sphere);
  const double gap = 0.01 * s.radius;
  ImpactResult r;
  const double m = s.sphere.density * 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
  if (s.sphereOnPlane) {
    btTransform pose;
    pose.setIdentity();
    world.createBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btx::BodyKind::Static, 0, pose,
                     &s.plane);
    ps.addParticle({0, 0, s.radius + gap}, s.radius);
    ps.store().velocity[0] = {s.tangentialSpeed, 0, -s.approachSpeed};
    r.effectiveMass = m;
    r.effectiveRadius = s.radius;
    r.effectiveYoung = ice::combineMaterials(s.sphere, s.plane, s.restitutionModel, s.sphere.restitution,
                                             s.sphere.friction).effectiveYoung;
  } else {
    ps.addParticle({-(s.radius + gap), 0, 0}, s.radius);
    ps.addParticle({s.radius + gap, 0, 0}, s.radius);
    ps.store().velocity[0] = {0.5 * s.approachSpeed, 0.5 * s.tangentialSpeed, 0};
    ps.store().velocity[1] = {-0.5 * s.approachSpeed, -0.5 * s.tangentialSpeed, 0};
    r.effectiveMass = 0.5 * m;
    r.effectiveRadius = 0.5 * s.radius;
    r.effectiveYoung = s.sphere.youngsModulus / (2.0 * (1.0 - s.sphere.poissonRatio * s.sphere.poissonRatio));
  }
  r.hertzContactDuration = ice::hertzContactDuration(r.effectiveMass, r.effectiveRadius, r.effectiveYoung,
                                                     s.approachSpeed);
  std::optional<CsvWriter> csv;
  if (!csvPath.empty())
    csv.emplace(csvPath, std::vector<std::string>{"time_s", "overlap_m", "normal_velocity_m_per_s",
                                                  "normal_force_N", "contact_slip_velocity_m_per_s"});
  auto measure = [&](double& overlap, double& vn, double& vt) {
    const auto& st = ps.store();
    if (s.sphereOnPlane) {
      overlap = s.radius - st.position[0].z();
      vn = -st.velocity[0].z();
      // slip of the sphere's contact point (0, 0, -R) on the plane: v + w x r
      vt = st.velocity[0].x() - st.angularVelocity[0].y() * s.radius;
    } else {
      overlap = 2 * s.radius - (st.position[1] - st.position[0]).norm();
      vn = st.velocity[0].x() - st.velocity[1].x();
      // slip at the contact point (the midpoint): (v0 + w0 x (R, 0, 0)) - (v1 + w1 x (-R, 0, 0)), along y
      vt = st.velocity[0].y() + st.angularVelocity[0].z() * s.radius - st.velocity[1].y() +
           st.angularVelocity[1].z() * s.radius;
    }
  };
  std::optional<VtkSeriesWriter> vtk;
  if (vtkEvery > 0) vtk.emplace(vtkDir);
  double prevOverlap = 0, vn = 0, vt = 0, t0 = -1, t1 = -1;
  measure(prevOverlap, vn, vt);
  // runaway guard: the approach and the contact in a bounded number of steps; the message names the
  // keys behind the larger part (a soft modulus makes the contact, not the approach, long)
  const double limit = 20.0 * r.hertzContactDuration + 4 * gap / s.approachSpeed;
  constexpr double kMaxSteps = 2e7;
  if (limit / s.timeStep > kMaxSteps) {
    const double approachSteps = 4 * gap / s.approachSpeed / s.timeStep;
    const double contactSteps = 20.0 * r.hertzContactDuration / s.timeStep;
    std::ostringstream m;
    m << "impact: the run would take " << limit / s.timeStep << " steps at 'dt' = " << s.timeStep
      << " s; allowed at most " << kMaxSteps << ": ";
    if (contactSteps >= approachSteps) {
      m << "the Hertz contact lasts " << r.hertzContactDuration << " s (20 of them are simulated) with 'ice-youngs-modulus' = "
        << s.sphere.youngsModulus << " Pa";
      if (s.sphereOnPlane) m << " and 'plane-youngs-modulus' = " << s.plane.youngsModulus << " Pa";
      m << ": raise the modulus or dt";
    } else {
      m << "the gap (" << gap << " m) at 'speed' = " << s.approachSpeed << " m/s: raise speed or dt";
    }
    throw ParameterError(m.str());
  }
  // dt against the contact it resolves: about 50 steps per Hertz contact (the advice), refused below 10
  const double advice = r.hertzContactDuration / 50.0;
  if (s.timeStep > 5.0 * advice) {
    std::ostringstream m;
    m << "parameter 'dt' = " << s.timeStep << " s is too large for this contact (Hertz duration "
      << r.hertzContactDuration << " s, fewer than 10 steps): the restitution would be meaningless; use dt <= "
      << advice << " s";
    throw ParameterError(m.str());
  }
  if (s.timeStep > advice && s.log)
    *s.log << "warning: 'dt' = " << s.timeStep << " s resolves the " << r.hertzContactDuration
           << " s contact with only " << r.hertzContactDuration / s.timeStep << " steps (advice: dt <= " << advice
           << " s, 50 steps)\n";
  while (world.time() < limit) {
    const double tPrev = world.time();
    world.step();
    double overlap = 0;
    measure(overlap, vn, vt);
    const double fn = std::abs(s.sphereOnPlane ? ps.store().force[0].z() + m * s.gravity : ps.store().force[0].x());
    r.maxOverlap = std::max(r.maxOverlap, overlap);
    r.maxNormalForce = std::max(r.maxNormalForce, fn);
    if (csv) csv->row({world.time(), overlap, vn, fn, vt});
    if (vtk && world.stepCount() % std::uint64_t(vtkEvery) == 0) vtk->write(world.time(), ps.store());
    // crossing times by linear interpolation between steps
    if (prevOverlap <= 0 && overlap > 0 && t0 < 0)
      t0 = tPrev + (world.time() - tPrev) * (-prevOverlap) / (overlap - prevOverlap);
    if (prevOverlap > 0 && overlap <= 0 && t0 >= 0) {
      t1 = tPrev + (world.time() - tPrev) * prevOverlap / (prevOverlap - overlap);
      break;
    }
    prevOverlap = overlap;
  }
  if (t0 < 0 || t1 < 0) throw std::runtime_error("impact: the spheres did not separate within the time limit");
  r.contactDuration = t1 - t0;
  r.restitution = -vn / s.approachSpeed;
  const auto& st = ps.store();
  // on the plane the sphere slides along x and friction spins it about +y (rolling forward); head-on,
  // sphere 0 slides along +y on sphere 1 and friction at its contact point (R, 0, 0) spins it about -z
  r.tangentialVelocityAfter = s.sphereOnPlane ? st.velocity[0].x() : st.velocity[0].y();
  r.spinAfter = s.sphereOnPlane ? st.angularVelocity[0].y() : -st.angularVelocity[0].z();
  r.contactSlipAfter = vt;
  return r;
}

namespace {

void declareImpact(Parameters& p) {
  p.text("mode", "sphere-sphere", "two equal spheres head-on, or one sphere on a plane",
         {"sphere-sphere", "sphere-plane"});
  p.positive("radius", 0.38, "m", "sphere radius");
  p.positive("speed", 1.0, "m/s", "relative approach speed");
  p.real("tangential-speed", 0.0, "m/s", "relative tangential speed (oblique impact)", -100.0, 100.0);
  p.positive("dt", 1e-5, "s", "time step");
  p.real("gravity", 0.0, "m/s^2", "gravitational acceleration (0: pure impact)", 0.0, 100.0);
  declareMaterial(p, "ice", ice::defaultIce());
  declareMaterial(p, "plane", ice::defaultIce());
  declareRestitutionModel(p);
}

int runImpactScene(const RunContext& ctx) {
  const Parameters& p = ctx.params;
  ImpactSetup s;
  s.sphereOnPlane = p.getText("mode") == "sphere-plane";
  if (ctx.log) *ctx.log << "impact: time series sampled every step; --vtk-every N writes a snapshot every N steps\n";
  s.radius = p.getReal("radius");
  s.approachSpeed = p.getReal("speed");
  s.tangentialSpeed = p.getReal("tangential-speed");
  s.timeStep = p.getReal("dt");
  s.gravity = p.getReal("gravity");
  s.sphere = readMaterial(p, "ice", "ice");
  s.plane = readMaterial(p, "plane", "plane");
  s.restitutionModel = readRestitutionModel(p);
  s.log = ctx.log;
  const ImpactResult r = runImpact(s, (ctx.outDir / "timeseries.csv").string(), ctx.vtkEvery, ctx.outDir.string());
  SummaryWriter sum(ctx.outDir / "summary.ini", "IceBond impact scene results");
  sum.add("contact_duration_s", r.contactDuration, "measured (overlap > 0)");
  sum.add("hertz_contact_duration_s", r.hertzContactDuration,
          "Hertz theory of an elastic impact, 2.868 (m*^2/(R* Y*^2 v0))^(1/5): the measured duration equals it at restitution 1 only");
  sum.add("restitution_measured", r.restitution);
  sum.add("restitution_input", s.sphere.restitution);
  sum.add("max_overlap_m", r.maxOverlap);
  sum.add("max_normal_force_N", r.maxNormalForce);
  sum.add("tangential_velocity_after_m_per_s", r.tangentialVelocityAfter, "sphere 0's centre, along tangential-speed");
  sum.add("spin_after_rad_per_s", r.spinAfter, "sphere 0, positive when rolling with that velocity");
  sum.add("contact_slip_after_m_per_s", r.contactSlipAfter, "slip of the contact point at separation");
  if (ctx.log)
    // the Hertz duration is the elastic one: a damped contact (e < 1) lasts longer, so say what is compared
    *ctx.log << "impact (" << p.getText("mode") << "): contact " << r.contactDuration << " s, "
             << r.contactDuration / r.hertzContactDuration << " x the elastic Hertz duration " << r.hertzContactDuration
             << " s (equal at restitution 1; the input is " << s.sphere.restitution << "), restitution measured "
             << r.restitution << "\nwrote " << (ctx.outDir / "timeseries.csv").string() << ", summary.ini, scene.ini\n";
  return 0;
}

const SceneRegistrar kImpact(SceneDefinition{"impact", "two ice spheres head-on, or a sphere on a plane (Hertz check at ice-restitution = 1)",
                                             declareImpact, runImpactScene, nullptr, /*writesVtk=*/true});

}  // namespace
}  // namespace icebond::scenes
