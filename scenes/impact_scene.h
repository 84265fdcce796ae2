#pragma once
#include <ostream>
// Scene `impact`: two equal ice spheres head-on, or one sphere dropped on a plane. Measures the
// contact duration (vs Hertz theory) and the rebound restitution (vs the input e). The same
// function serves the CLI scene and the tests.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bullet_ext/ice_world.h"
#include "ice/material.h"
#include "runtime/output.h"
#include "runtime/stepped_scene.h"

namespace icebond::scenes {

struct ImpactSetup {
  bool sphereOnPlane = false;
  double radius = 0.38;          // [m]
  double approachSpeed = 1.0;    // relative normal speed at first touch [m/s]
  double timeStep = 1e-5;        // [s]
  double gravity = 0.0;          // [m/s^2] (0: pure impact)
  ice::Material sphere = ice::defaultIce();
  ice::Material plane = ice::defaultIce();  // sphere-on-plane only
  ice::RestitutionModel restitutionModel = ice::RestitutionModel::ExactHertz;
  double tangentialSpeed = 0.0;  // relative tangential speed [m/s] (oblique impact)
  std::ostream* log = nullptr;   // warnings (a dt above the advice)
};

struct ImpactResult {
  double contactDuration = 0.0;        // measured, overlap > 0 [s]
  double hertzContactDuration = 0.0;   // 2.868 (m*^2/(R* Y*^2 v0))^(1/5) [s]
  double restitution = 0.0;            // separation speed / approach speed [-]
  double maxOverlap = 0.0;             // [m]
  double maxNormalForce = 0.0;         // [N]
  // sphere 0 at separation: its centre's tangential velocity (along the tangential-speed direction), its
  // spin about the axis normal to the plane of the motion (positive: rolling with that velocity), and
  // the slip speed of the contact point
  double tangentialVelocityAfter = 0.0;  // [m/s]
  double spinAfter = 0.0;                // [rad/s]
  double contactSlipAfter = 0.0;         // [m/s]
  double effectiveMass = 0.0, effectiveRadius = 0.0, effectiveYoung = 0.0;
};

// The impact as a stepped scene (runtime/stepped_scene.h), sampled every step; it ends when the
// spheres separate. runImpact() steps it in memory.
class ImpactScene final : public SteppedScene {
 public:
  void prepare(const ImpactSetup& setup);
  void open(const std::filesystem::path& csvPath, int vtkEvery, const std::filesystem::path& vtkDir, bool append);
  // The measured result (throws when the spheres have not separated).
  const ImpactResult& finish();

  void build(const RunContext& ctx) override;
  void openOutputs(const RunContext& ctx, bool append) override {
    open(m_outDir / "timeseries.csv", ctx.vtkEvery, m_outDir, append);
  }
  double timeStep() const override { return m_setup.timeStep; }
  double duration() const override { return m_duration; }
  double outputInterval() const override { return m_setup.timeStep; }
  double time() const override { return m_world->time(); }
  void step() override { m_world->step(); }
  void record(long stepsInInterval) override;
  bool finished() const override { return m_t1 >= 0; }
  void checkHealth() const override { m_world->particles().checkFinite(m_world->time()); }
  std::vector<std::filesystem::path> growingOutputs() const override { return {m_outDir / "timeseries.csv"}; }
  void flushOutputs() override {
    if (m_csv) m_csv->flush();
  }
  void writeSummary(const RunContext& ctx, bool complete) override;
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

 private:
  void measure(double& overlap, double& vn, double& vt) const;
  ImpactSetup m_setup;
  ImpactResult m_result;
  std::string m_mode;
  std::filesystem::path m_outDir;
  std::unique_ptr<btx::IceWorld> m_world;
  double m_mass = 0.0, m_limit = 0.0, m_duration = 0.0;
  double m_prevOverlap = 0.0, m_vn = 0.0, m_vt = 0.0, m_t0 = -1.0, m_t1 = -1.0;  // crossing times (-1: not yet)
  std::optional<CsvWriter> m_csv;
  std::optional<VtkSeriesWriter> m_vtk;
  int m_vtkEvery = 0;
  std::vector<double> m_vtkTimes;
};

// Runs the impact; when csvPath is non-empty writes the time series there.
// With vtkEvery > 0 also writes particle snapshots every vtkEvery steps into vtkDir.
ImpactResult runImpact(const ImpactSetup& setup, const std::string& csvPath = "", int vtkEvery = 0,
                       const std::string& vtkDir = "");

}  // namespace icebond::scenes
