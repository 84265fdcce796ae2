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
#include "runtime/stepped_scene.h"

namespace icebond::scenes {

void ImpactScene::prepare(const ImpactSetup& s) {
  requirePositive("radius", s.radius);
  requirePositive("speed", s.approachSpeed);
  requirePositive("dt", s.timeStep);
  m_setup = s;
  btx::IceWorldConfig wc;
  wc.timeStep = s.timeStep;
  wc.particles.gravity = Eigen::Vector3d(0, 0, -s.gravity);
  wc.particles.restitutionModel = s.restitutionModel;
  wc.particles.skin = 0.05 * s.radius;
  m_world = std::make_unique<btx::IceWorld>(wc);
  auto& ps = m_world->particles();
  ps.setMaterial(0, s.sphere);
  const double gap = 0.01 * s.radius;
  ImpactResult& r = m_result;
  m_mass = s.sphere.density * 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
  if (s.sphereOnPlane) {
    btTransform pose;
    pose.setIdentity();
    m_world->createBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btx::BodyKind::Static, 0, pose,
                        &s.plane);
    ps.addParticle({0, 0, s.radius + gap}, s.radius);
    ps.store().velocity[0] = {s.tangentialSpeed, 0, -s.approachSpeed};
    r.effectiveMass = m_mass;
    r.effectiveRadius = s.radius;
    r.effectiveYoung = ice::combineMaterials(s.sphere, s.plane, s.restitutionModel, s.sphere.restitution,
                                             s.sphere.friction).effectiveYoung;
  } else {
    ps.addParticle({-(s.radius + gap), 0, 0}, s.radius);
    ps.addParticle({s.radius + gap, 0, 0}, s.radius);
    ps.store().velocity[0] = {0.5 * s.approachSpeed, 0.5 * s.tangentialSpeed, 0};
    ps.store().velocity[1] = {-0.5 * s.approachSpeed, -0.5 * s.tangentialSpeed, 0};
    r.effectiveMass = 0.5 * m_mass;
    r.effectiveRadius = 0.5 * s.radius;
    r.effectiveYoung = s.sphere.youngsModulus / (2.0 * (1.0 - s.sphere.poissonRatio * s.sphere.poissonRatio));
  }
  r.hertzContactDuration = ice::hertzContactDuration(r.effectiveMass, r.effectiveRadius, r.effectiveYoung,
                                                     s.approachSpeed);
  // runaway guard: the approach and the contact in a bounded number of steps; the message names the
  // keys behind the larger part (a soft modulus makes the contact, not the approach, long)
  m_limit = 20.0 * r.hertzContactDuration + 4 * gap / s.approachSpeed;
  constexpr double kMaxSteps = 2e7;
  if (m_limit / s.timeStep > kMaxSteps) {
    const double approachSteps = 4 * gap / s.approachSpeed / s.timeStep;
    const double contactSteps = 20.0 * r.hertzContactDuration / s.timeStep;
    std::ostringstream m;
    m << "impact: the run would take " << m_limit / s.timeStep << " steps at 'dt' = " << s.timeStep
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
  // the loop's steps: as many as reach the limit (the run ends at separation, long before)
  m_duration = std::ceil(m_limit / s.timeStep) * s.timeStep;
  measure(m_prevOverlap, m_vn, m_vt);
}

void ImpactScene::open(const std::filesystem::path& csvPath, int vtkEvery, const std::filesystem::path& vtkDir,
                       bool append) {
  if (!csvPath.empty())
    m_csv.emplace(csvPath, std::vector<std::string>{"time_s", "overlap_m", "normal_velocity_m_per_s",
                                                    "normal_force_N", "contact_slip_velocity_m_per_s"}, append);
  m_vtkEvery = vtkEvery;
  if (vtkEvery > 0) {
    m_vtk.emplace(vtkDir);
    if (append) m_vtk->restore(m_vtkTimes);
  }
}

void ImpactScene::measure(double& overlap, double& vn, double& vt) const {
  const auto& st = m_world->particles().store();
  const ImpactSetup& s = m_setup;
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
}

// Every step is a sample (outputInterval = dt); t = 0 writes no row.
void ImpactScene::record(long stepsInInterval) {
  if (stepsInInterval == 0) return;
  btx::IceWorld& world = *m_world;
  const auto& ps = world.particles();
  const ImpactSetup& s = m_setup;
  ImpactResult& r = m_result;
  double overlap = 0;
  measure(overlap, m_vn, m_vt);
  const double fn = std::abs(s.sphereOnPlane ? ps.store().force[0].z() + m_mass * s.gravity : ps.store().force[0].x());
  r.maxOverlap = std::max(r.maxOverlap, overlap);
  r.maxNormalForce = std::max(r.maxNormalForce, fn);
  if (m_csv) m_csv->row({world.time(), overlap, m_vn, fn, m_vt});
  if (m_vtk && world.stepCount() % std::uint64_t(m_vtkEvery) == 0) m_vtk->write(world.time(), ps.store());
  // crossing times by linear interpolation between steps
  const double tPrev = world.time() - s.timeStep, t = world.time();
  if (m_prevOverlap <= 0 && overlap > 0 && m_t0 < 0) m_t0 = tPrev + (t - tPrev) * (-m_prevOverlap) / (overlap - m_prevOverlap);
  if (m_prevOverlap > 0 && overlap <= 0 && m_t0 >= 0) m_t1 = tPrev + (t - tPrev) * m_prevOverlap / (m_prevOverlap - overlap);
  m_prevOverlap = overlap;
}

const ImpactResult& ImpactScene::finish() {
  if (m_t0 < 0 || m_t1 < 0) throw std::runtime_error("impact: the spheres did not separate within the time limit");
  ImpactResult& r = m_result;
  const ImpactSetup& s = m_setup;
  r.contactDuration = m_t1 - m_t0;
  r.restitution = -m_vn / s.approachSpeed;
  const auto& st = m_world->particles().store();
  // on the plane the sphere slides along x and friction spins it about +y (rolling forward); head-on,
  // sphere 0 slides along +y on sphere 1 and friction at its contact point (R, 0, 0) spins it about -z
  r.tangentialVelocityAfter = s.sphereOnPlane ? st.velocity[0].x() : st.velocity[0].y();
  r.spinAfter = s.sphereOnPlane ? st.angularVelocity[0].y() : -st.angularVelocity[0].z();
  r.contactSlipAfter = m_vt;
  return r;
}

void ImpactScene::saveState(StateWriter& out) const {
  out.tag("impact");
  m_world->saveState(out);
  out.write(m_prevOverlap);
  out.write(m_vn);
  out.write(m_vt);
  out.write(m_t0);
  out.write(m_t1);
  out.write(m_result.maxOverlap);
  out.write(m_result.maxNormalForce);
  out.writeVector(m_vtk ? m_vtk->times() : std::vector<double>{});
}

void ImpactScene::loadState(StateReader& in) {
  in.expectTag("impact");
  m_world->loadState(in);
  in.read(m_prevOverlap);
  in.read(m_vn);
  in.read(m_vt);
  in.read(m_t0);
  in.read(m_t1);
  in.read(m_result.maxOverlap);
  in.read(m_result.maxNormalForce);
  in.readVector(m_vtkTimes);
}

ImpactResult runImpact(const ImpactSetup& s, const std::string& csvPath, int vtkEvery, const std::string& vtkDir) {
  ImpactScene scene;
  scene.prepare(s);
  scene.open(csvPath, vtkEvery, vtkDir, false);
  stepThrough(scene, nullptr, true, "impact");
  return scene.finish();
}

ImpactSetup impactSetupFromParameters(const Parameters& p) {
  ImpactSetup s;
  s.sphereOnPlane = p.getText("mode") == "sphere-plane";
  s.radius = p.getReal("radius");
  s.approachSpeed = p.getReal("speed");
  s.tangentialSpeed = p.getReal("tangential-speed");
  s.timeStep = p.getReal("dt");
  s.gravity = p.getReal("gravity");
  s.sphere = readMaterial(p, "ice", "ice");
  s.plane = readMaterial(p, "plane", "plane");
  s.restitutionModel = readRestitutionModel(p);
  return s;
}

void ImpactScene::build(const RunContext& ctx) {
  m_outDir = ctx.outDir;
  m_mode = ctx.params.getText("mode");
  ImpactSetup s = impactSetupFromParameters(ctx.params);
  if (ctx.log) *ctx.log << "impact: time series sampled every step; --vtk-every N writes a snapshot every N steps\n";
  s.log = ctx.log;
  prepare(s);
}

void ImpactScene::writeSummary(const RunContext& ctx, bool complete) {
  flushOutputs();
  SummaryWriter sum(ctx.outDir / "summary.ini", "IceBond impact scene results");
  if (!complete) {
    sum.add("complete", std::string("false"), "stopped before the spheres separated; nothing is measured");
    sum.add("simulated_s", m_world->time());
    return;
  }
  const ImpactResult& r = finish();
  const ImpactSetup& s = m_setup;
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
    *ctx.log << "impact (" << m_mode << "): contact " << r.contactDuration << " s, "
             << r.contactDuration / r.hertzContactDuration << " x the elastic Hertz duration " << r.hertzContactDuration
             << " s (equal at restitution 1; the input is " << s.sphere.restitution << "), restitution measured "
             << r.restitution << "\nwrote " << (ctx.outDir / "timeseries.csv").string() << ", summary.ini, scene.ini\n";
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
  ImpactScene scene;
  return runSteppedScene(scene, ctx);
}

const SceneRegistrar kImpact(SceneDefinition{"impact", "two ice spheres head-on, or a sphere on a plane (Hertz check at ice-restitution = 1)",
                                             declareImpact, runImpactScene,
                                             [] { return std::unique_ptr<SteppedScene>(new ImpactScene()); },
                                             /*writesVtk=*/true});

}  // namespace
}  // namespace icebond::scenes
