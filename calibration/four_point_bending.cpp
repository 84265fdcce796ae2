#include "calibration/four_point_bending.h"

#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/ice_world.h"
#include "ice/bond_system.h"
#include "ice/ice_sheet.h"
#include "ice/lattice_stability.h"
#include "runtime/bond_output.h"
#include "runtime/output.h"
#include "runtime/scene_common.h"

namespace icebond::scenes {

double minimumBeamWidth(double thickness, int layers) {
  const double d = ice::sheetParticleDiameter(thickness, layers);
  return d * (1.0 + std::sqrt(3.0) + (layers > 1 ? std::sqrt(3.0) / 6.0 : 0.0));
}

FourPointBendingGeometry fourPointBendingGeometry(const FourPointBendingSetup& s) {
  FourPointBendingGeometry g;
  g.thickness = s.thickness;
  g.diameter = ice::sheetParticleDiameter(s.thickness, s.layers);
  g.width = s.width > 0 ? s.width : g.diameter * (1.0 + 1.5 * std::sqrt(3.0));
  g.supportSpan = s.supportSpan > 0 ? s.supportSpan : 8.0 * s.thickness;
  g.loadingSpan = s.loadingSpan > 0 ? s.loadingSpan : g.supportSpan / 3.0;
  if (s.snapSpans) {
    // whole diameters: the box (a whole number of D, below) centres mid-span on the lattice's D/2 grid,
    // so every support and pin then sits at the same place relative to the particle columns
    g.supportSpan = std::max(2.0, std::round(g.supportSpan / g.diameter)) * g.diameter;
    g.loadingSpan = std::max(1.0, std::round(g.loadingSpan / g.diameter)) * g.diameter;
  }
  // default overhang: at least 1.5 D, and a box length of whole diameters, so that the cut lattice is
  // mirror-symmetric about mid-span (every row's sites lie on a D/2 grid)
  g.overhang = s.overhang > 0 ? s.overhang
                              : 0.5 * (std::ceil((g.supportSpan + 3.0 * g.diameter) / g.diameter - 1e-9) * g.diameter -
                                       g.supportSpan);
  g.length = g.supportSpan + 2.0 * g.overhang;
  g.pinRadius = s.pinRadius > 0 ? s.pinRadius : 0.25 * s.thickness;
  return g;
}

void FourPointBendingSetup::validate() const {
  requireRange("thickness", thickness, 0.05, true, 100.0, true);
  requireRange("layers", layers, 2, true, 50, true);
  const FourPointBendingGeometry g = fourPointBendingGeometry(*this);
  if (width > 0) requireRange("width", width, minimumBeamWidth(thickness, layers), true, 1e3, true);
  requireRange("support-span", g.supportSpan, 2.0 * g.diameter, true, 1e4, true);
  if (g.loadingSpan >= g.supportSpan) {
    std::ostringstream m;
    m << "parameter 'loading-span' = " << (loadingSpan > 0 ? loadingSpan : g.loadingSpan) << " m"
      << (snapSpans ? " (" + std::to_string(g.loadingSpan) + " m in whole diameters)" : std::string())
      << " is out of range: allowed (0, " << g.supportSpan << ") m, below the support span";
    throw ParameterError(m.str());
  }
  requireRange("pin-speed", pinSpeed, 0.0, false, 10.0, true);
  requireRange("ramp-time", rampTime, 0.0, true, 1e3, true);
  requireRange("gravity", gravity, 0.0, true, 100.0, true);
  ice.validate();
  pin.validate();
  bond.validate();
}

namespace {

// Moves the loading pins upward: v(t) = v ramp(t), ramp a half cosine over rampTime.
class PinDriver : public btx::StepParticipant {
 public:
  PinDriver(std::vector<btRigidBody*> pins, double speed, double rampTime)
      : m_pins(std::move(pins)), m_speed(speed), m_ramp(rampTime) {
    for (btRigidBody* p : m_pins) m_z0.push_back(p->getWorldTransform().getOrigin().z());
  }
  std::string name() const override { return "four-point-bending pins"; }
  double speed(double t) const {
    return t >= m_ramp ? m_speed : m_speed * 0.5 * (1.0 - std::cos(M_PI * t / m_ramp));
  }
  double travel(double t) const {
    if (t >= m_ramp) return m_speed * (t - 0.5 * m_ramp);
    return 0.5 * m_speed * (t - m_ramp / M_PI * std::sin(M_PI * t / m_ramp));
  }
  void beginStep(btx::IceWorld& world, double) override {
    const double t = world.time();
    for (std::size_t k = 0; k < m_pins.size(); ++k) {
      btTransform pose = m_pins[k]->getWorldTransform();
      pose.getOrigin().setZ(m_z0[k] + travel(t));
      m_pins[k]->setWorldTransform(pose);
      m_pins[k]->setInterpolationWorldTransform(pose);
      m_pins[k]->setLinearVelocity(btVector3(0, 0, speed(t)));
      m_pins[k]->setAngularVelocity(btVector3(0, 0, 0));
    }
  }

 private:
  std::vector<btRigidBody*> m_pins;
  std::vector<double> m_z0;
  double m_speed, m_ramp;
};

btRigidBody& addCylinder(btx::IceWorld& world, double radius, double halfLength, const Eigen::Vector3d& centre,
                         const ice::Material& material) {
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btx::toBullet(centre));
  auto shape = std::make_unique<btCylinderShape>(btVector3(radius, halfLength, radius));  // axis y
  return world.createBody(std::move(shape), btx::BodyKind::Kinematic, 0.0, pose, &material);
}

std::string rowsText(const std::vector<int>& rows) {
  std::ostringstream t;
  for (std::size_t k = 0; k < rows.size(); ++k) t << (k ? "/" : "") << rows[k];
  return t.str();
}

// The sums of a least-squares line fit of y on x.
struct LineFitSums {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  LineFitSums(const std::vector<double>& x, const std::vector<double>& y) : n(double(x.size())) {
    for (std::size_t k = 0; k < x.size(); ++k) {
      sx += x[k];
      sy += y[k];
      sxx += x[k] * x[k];
      sxy += x[k] * y[k];
    }
  }
  double denominator() const { return n * sxx - sx * sx; }
  double slope() const { return (n * sxy - sx * sy) / denominator(); }
};

// Least-squares slope of y on x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2) return 0.0;
  const LineFitSums f(x, y);
  return f.denominator() != 0.0 ? f.slope() : 0.0;
}

}  // namespace

FourPointBendingResult runFourPointBending(const FourPointBendingSetup& s, const std::filesystem::path& outDir,
                                           std::ostream* log) {
  s.validate();
  const auto wallStart = std::chrono::steady_clock::now();
  FourPointBendingResult res;
  const FourPointBendingGeometry g = fourPointBendingGeometry(s);
  const double h = g.thickness, d = g.diameter, b = g.width;
  const double L = g.supportSpan, li = g.loadingSpan, pinRadius = g.pinRadius;
  res.supportSpan = L;
  res.loadingSpan = li;
  res.width = b;
  res.thickness = h;
  res.diameter = d;

  // world and beam
  btx::IceWorldConfig wc;
  wc.particles.gravity = Eigen::Vector3d(0, 0, -s.gravity);
  wc.timeStep = 1e-5;  // replaced below once the lattice is known
  wc.finiteCheckInterval = 0;
  auto bonds = std::make_shared<ice::BondSystem>(ice::BondSystemConfig{s.criterion, s.normalStress, true});
  ice::IceSheetSpec spec;
  spec.thickness = h;
  spec.layers = s.layers;
  spec.cutToBox = true;
  spec.lengthX = g.length;
  spec.widthY = b;
  spec.floating = false;
  spec.bottomZ = 0.0;
  spec.bond = s.bond;
  // the lattice decides the step (kStableStepFraction of its damped stability limit), so build it in
  // a scratch system first
  {
    ice::ParticleSystem scratch(wc.particles);
    scratch.setMaterial(0, s.ice);
    ice::BondSystem scratchBonds;
    ice::buildIceSheet(scratch, scratchBonds, spec);
    res.stepLimit = ice::latticeStabilityLimit(scratch, scratchBonds).dampedCriticalStep;
  }
  double dt = s.timeStep > 0 ? s.timeStep : ice::kStableStepFraction * res.stepLimit;
  requireRange("dt", dt, 0.0, false, 1.0, true);
  if (s.timeStep > 0) checkLatticeTimeStep(dt, res.stepLimit, log);
  wc.timeStep = dt;
  res.timeStep = dt;
  btx::IceWorld world(wc);
  auto& ps = world.particles();
  ps.setMaterial(0, s.ice);
  const ice::IceSheetInfo info = ice::buildIceSheet(ps, *bonds, spec);
  ps.addInteraction(bonds);
  res.particles = info.particleCount;
  res.bonds = info.bondCount;
  res.length = g.length;
  res.rowsPerLayer = info.rowsPerLayer;
  const double xc = 0.5 * g.length;
  const double yc = 0.5 * (info.lower.y() + info.upper.y());
  const double halfLength = 0.5 * (info.upper.y() - info.lower.y()) + pinRadius;

  // supports on top (fixed), loading pins below (driven upward), each placed so that it just touches
  // the nearest sphere (the lattice surface is not flat: between two spheres a cylinder would hang
  // up to ~R + r - sqrt((R + r)^2 - (D/2)^2) short of it)
  const auto& pos = ps.store().position;
  const double reach = 0.5 * d + pinRadius;
  auto touchingHeight = [&](double x, bool above) {
    double best = above ? -1e300 : 1e300;
    for (const auto& c : pos) {
      const double dx = std::abs(c.x() - x);
      if (dx >= reach) continue;
      const double dz = std::sqrt(reach * reach - dx * dx);
      best = above ? std::max(best, c.z() + dz) : std::min(best, c.z() - dz);
    }
    return best;
  };
  std::vector<btRigidBody*> pins;
  for (double sign : {-1.0, 1.0}) {
    const double x = xc + sign * 0.5 * L;
    addCylinder(world, pinRadius, halfLength, {x, yc, touchingHeight(x, true)}, s.pin);
  }
  for (double sign : {-1.0, 1.0}) {
    const double x = xc + sign * 0.5 * li;
    btRigidBody& p = addCylinder(world, pinRadius, halfLength, {x, yc, touchingHeight(x, false)}, s.pin);
    world.markExternallyIntegrated(p);
    pins.push_back(&p);
  }
  auto& driver = static_cast<PinDriver&>(world.addParticipant(std::make_unique<PinDriver>(pins, s.pinSpeed, s.rampTime)));

  // deflection: mid-span height minus support height, both from particles of every layer and row.
  // Mid-span: the mean over |x - xc| < 0.75 D (symmetric about xc, as the beam is). Supports: the
  // lattice puts the particles near a support unevenly on its two sides, and the beam there has a
  // slope, so a mean would be biased by slope x mean offset; instead a least-squares line
  // z = a + s u in the inward distance u = L/2 - |x - xc| over |u| < D (both supports pooled, the beam
  // being symmetric) gives the height at the support line, a.
  std::vector<std::uint32_t> mid, sup;
  std::vector<double> supInward;  // u of each sup particle at the start [m]
  const auto& st = ps.store();
  for (std::size_t p = 0; p < st.size(); ++p) {
    const double x = st.position[p].x();
    if (std::abs(x - xc) < 0.75 * d) mid.push_back(std::uint32_t(p));
    const double u = 0.5 * L - std::abs(x - xc);
    if (std::abs(u) < d) {
      sup.push_back(std::uint32_t(p));
      supInward.push_back(u);
    }
  }
  auto meanZ = [&](const std::vector<std::uint32_t>& g) {
    double z = 0;
    for (std::uint32_t p : g) z += st.position[p].z();
    return z / double(g.size());
  };
  std::vector<double> supZ(sup.size());
  auto supportZ = [&]() {
    for (std::size_t k = 0; k < sup.size(); ++k) supZ[k] = st.position[sup[k]].z();
    const LineFitSums f(supInward, supZ);  // z against the inward distance: its value at u = 0
    if (std::abs(f.denominator()) <= 1e-12 * f.n * f.n * d * d) return f.sy / f.n;  // all at one u: the mean
    return (f.sy - f.slope() * f.sx) / f.n;
  };
  const double offset0 = meanZ(mid) - supportZ();
  const double stressPerForce = 3.0 * (L - li) / (2.0 * b * h * h);  // Eq. 9 [1/m^2]

  // outputs
  std::optional<CsvWriter> csv;
  std::optional<BrokenBondsWriter> broken;
  std::optional<VtkSeriesWriter> vtk;
  if (!outDir.empty()) {
    csv.emplace(outDir / "timeseries.csv", std::vector<std::string>{"time_s", "pin_force_N", "deflection_m",
                                                                     "flexural_stress_Pa", "broken_bonds",
                                                                     "pin_travel_m"});
    broken.emplace(outDir / "broken_bonds.csv");
    if (s.vtkEvery > 0) vtk.emplace(outDir);
  }
  std::vector<double> intact, piece;
  if (log)
    *log << "four-point-bending: h = " << h << " m (" << s.layers << " layers, D = " << d << " m), b = " << b
         << " m (rows per layer " << rowsText(info.rowsPerLayer) << "), L = " << L << " m (L/h = " << L / h
         << "), Li = " << li << " m, beam " << res.length << " m; " << info.particleCount << " particles, "
         << info.bondCount << " bonds; dt = " << dt << " s (" << dt / res.stepLimit
         << " of the lattice's stability limit " << res.stepLimit << " s), pin speed " << s.pinSpeed
         << " m/s, bond E = " << s.bond.youngsModulus << " Pa, sigma_c = " << s.bond.tensileStrength << " Pa, tau_c = " << s.bond.shearStrength
         << " Pa\n";

  const double sampleInterval = s.sampleInterval > 0 ? s.sampleInterval : 2e-5 * h / s.pinSpeed;
  const long stepsPerSample = std::max(1L, std::lround(sampleInterval / dt));
  const double maxTravel = s.maxTravel > 0 ? s.maxTravel : 0.02 * h;
  const long maxSteps = std::lround((maxTravel / s.pinSpeed + 0.5 * s.rampTime) / dt);
  double forceSum = 0.0;
  long forceCount = 0;
  long samplesAfterFailure = -1;
  long sampleIndex = 0;
  auto sample = [&]() {
    FourPointBendingSample smp;
    smp.time = world.time();
    smp.pinForce = forceCount > 0 ? forceSum / double(forceCount) : 0.0;
    smp.deflection = meanZ(mid) - supportZ() - offset0;
    smp.stress = stressPerForce * smp.pinForce;
    smp.pinTravel = driver.travel(world.time());
    smp.brokenBonds = bonds->brokenCount();
    forceSum = 0.0;
    forceCount = 0;
    res.samples.push_back(smp);
    if (csv) csv->row({smp.time, smp.pinForce, smp.deflection, smp.stress, double(smp.brokenBonds), smp.pinTravel});
    if (broken) broken->write(*bonds);
    if (vtk && sampleIndex % s.vtkEvery == 0) {
      bonds->intactBondsPerParticle(st.size(), intact);
      bonds->pieceIds(st.id, piece);
      vtk->write(smp.time, st, {{"intact_bonds", &intact}, {"piece_id", &piece}});
    }
    ++sampleIndex;
    if (smp.stress > res.flexuralStrength) {
      res.flexuralStrength = smp.stress;
      res.peakTime = smp.time;
      res.deflectionAtPeak = smp.deflection;
    }
    if (!res.failed && smp.brokenBonds > 0 && smp.stress < 0.5 * res.flexuralStrength) {
      res.failed = true;
      samplesAfterFailure = 0;
    } else if (samplesAfterFailure >= 0) {
      ++samplesAfterFailure;
    }
  };
  Progress progress(log, "four-point-bending", maxSteps * dt, log == nullptr);
  sample();
  for (long step = 1; step <= maxSteps; ++step) {
    world.step();
    double f = 0.0;
    for (btRigidBody* p : pins) f -= world.iceWrench(*p).force.z();
    forceSum += f;
    ++forceCount;
    // the first break: the bond was flagged in this step's force pass and broken in its commit, so this
    // step's pin force is the load the beam carried when it broke
    if (res.firstBreakTime < 0 && bonds->brokenCount() > 0) {
      res.firstBreakTime = bonds->events().front().time;
      res.stressAtFirstBreak = stressPerForce * f;
    }
    if (step % stepsPerSample == 0 || step == maxSteps) {
      ps.checkFinite(world.time());
      sample();
      progress.update(world.time(), "stress " + std::to_string(res.samples.back().stress * 1e-6) + " MPa");
      if (s.stopAfterFailure && samplesAfterFailure >= 10) break;
    }
  }
  progress.finish(world.time());

  // Eq. 10 from the linear range: 40 % .. 80 % of the stress at the first break, before it (the
  // undamaged beam). Below ~20-40 % the Hertz contacts of supports and pins are still seating and the
  // slope is lower (default beam: 4.47 GPa at 10-20 %, 4.70-4.73 GPa from 20 to 95 %); a window
  // tied to the peak instead moves with the progressive failure (docs/calibration.md)
  const double reference = res.firstBreakTime >= 0 ? res.stressAtFirstBreak : res.flexuralStrength;
  const double breakTime = res.firstBreakTime >= 0 ? res.firstBreakTime : res.peakTime;
  std::vector<double> sig, def;
  for (double lo : {0.4, 0.2}) {
    const double hi = lo == 0.4 ? 0.8 : 0.95;
    sig.clear();
    def.clear();
    for (const auto& smp : res.samples) {
      if (smp.time >= breakTime) break;
      if (smp.stress >= lo * reference && smp.stress <= hi * reference) {
        sig.push_back(smp.stress);
        def.push_back(smp.deflection);
      }
    }
    res.modulusFitRange = {lo * reference, hi * reference};
    if (sig.size() >= 4) break;  // else: few samples before an early break, widen once
  }
  const double m = slope(sig, def);  // [m/Pa]
  const double c = 0.5 * (L - li);
  res.beamModulus = m > 0 ? (3.0 * L * L - 4.0 * c * c) / (12.0 * h * m) : 0.0;
  res.brokenBonds = bonds->brokenCount();
  for (const auto& e : bonds->events()) {
    if (e.mode == ice::BondFailureMode::Tension) ++res.tensionBreaks;
    if (e.mode == ice::BondFailureMode::Shear) ++res.shearBreaks;
  }
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

  if (!outDir.empty()) {
    SummaryWriter sum(outDir / "summary.ini", "IceBond four-point bending (Jang & Kim 2021 Eq. 9-10)");
    sum.add("flexural_strength_Pa", res.flexuralStrength, "peak of sigma = 3 F (L - Li) / (2 b h^2), Eq. 9");
    sum.add("beam_modulus_Pa", res.beamModulus, "Eq. 10 from the slope of deflection vs sigma between the stresses below");
    sum.add("modulus_fit_from_Pa", res.modulusFitRange[0], "40 % of the stress at the first break");
    sum.add("modulus_fit_to_Pa", res.modulusFitRange[1], "80 % of it (samples before the first break)");
    sum.add("support_span_m", L, "L");
    sum.add("loading_span_m", li, "Li");
    sum.add("span_to_thickness", L / h, "L / h");
    sum.add("width_m", b, "b, bounding width of the specimen (the lattice is cut to it)");
    sum.add("thickness_m", h, "h, bounding thickness (Eq. 8)");
    sum.add("particle_diameter_m", d, "Eq. 8");
    sum.add("rows_per_layer", rowsText(info.rowsPerLayer), "lattice rows across b, bottom layer first");
    sum.add("beam_length_m", res.length, "L + 2 overhang");
    sum.add("overhang_m", g.overhang, "beam beyond each support");
    sum.add("pin_radius_m", pinRadius, "supports and loading pins");
    sum.add("particles", double(res.particles));
    sum.add("bonds", double(res.bonds));
    sum.add("broken_bonds", double(res.brokenBonds));
    sum.add("tension_breaks", double(res.tensionBreaks));
    sum.add("shear_breaks", double(res.shearBreaks));
    sum.add("bond_youngs_modulus_Pa", s.bond.youngsModulus, "bond modulus: k_n = E / D");
    sum.add("bond_strength_Pa", s.bond.tensileStrength, "sigma_c");
    sum.add("bond_shear_strength_Pa", s.bond.shearStrength, "tau_c");
    sum.add("bond_damping", s.bond.dampingRatio);
    sum.add("pin_speed_m_per_s", s.pinSpeed);
    sum.add("time_step_s", dt);
    sum.add("step_limit_s", res.stepLimit, "stability limit of the bonded lattice with its damping (ice/lattice_stability.h)");
    sum.add("peak_time_s", res.peakTime);
    sum.add("deflection_at_peak_m", res.deflectionAtPeak);
    sum.add("first_break_time_s", res.firstBreakTime);
    sum.add("stress_at_first_break_Pa", res.stressAtFirstBreak, "Eq. 9 from the pin force of the step in which the first bond broke");
    sum.add("failed", res.failed ? "true" : "false", "the stress fell below half its peak after bonds broke");
    sum.add("wall_s", res.wallSeconds);
  }
  if (log)
    *log << std::setprecision(6) << "four-point-bending: flexural strength " << res.flexuralStrength * 1e-6
         << " MPa at t = " << res.peakTime << " s (deflection " << res.deflectionAtPeak * 1e3
         << " mm), beam modulus " << res.beamModulus * 1e-9 << " GPa, " << res.brokenBonds << " broken bonds ("
         << res.tensionBreaks << " tension, " << res.shearBreaks << " shear)" << (res.failed ? "" : ", NO FAILURE")
         << ", wall " << res.wallSeconds << " s\n";
  if (log) {
    *log << "phases:";
    for (int ph = 0; ph < btx::PhaseTimings::Count; ++ph)
      *log << " " << btx::PhaseTimings::name(ph) << "=" << std::setprecision(3) << world.timings().seconds[ph] << "s";
    *log << "\n";
  }
  return res;
}

}  // namespace icebond::scenes
