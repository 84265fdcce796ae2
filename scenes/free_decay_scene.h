#pragma once
// Scene `free-decay`: the reference Arctic Spar (floater/arctic_spar.h) released from an offset in one
// DOF, its motion recorded and its natural period and damping ratio estimated
// (hydro/decay_analysis.h), printed next to the paper's Table 2 (Jang & Kim 2021):
//   icebond run free-decay --set dof=heave --set offset=2 --out DIR
// writes DIR/timeseries.csv (time_s, surge_m, sway_m, heave_m, roll_deg, pitch_deg, yaw_deg, load
// columns) and DIR/summary.ini (period_s, damping_ratio, ...). The mooring is either the linear
// stand-in of the hull design (spring at the fairlead level + constant vertical pull; default) or the
// 14-line system of mooring/arctic_spar_mooring.h (quasi-static catenary or lumped-mass lines), with
// hull and mooring designed together (designArcticSparWithMooring).
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hydro/decay_analysis.h"
#include "hydro/radiation_memory.h"
#include "bullet_ext/hull_body.h"
#include "bullet_ext/ice_world.h"
#include "floater/arctic_spar.h"
#include "runtime/output.h"
#include "runtime/stepped_scene.h"

namespace icebond::scenes {

using FreeDecayMooring = SparMooring;

struct FreeDecaySetup {
  // a floater definition file (floater/floater.h); empty: the built-in design calculation of `spar`
  std::string floaterFile;
  ArcticSparInputs spar;
  int dof = 2;                         // 0..5 surge..yaw
  double offset = 2.0;                 // initial offset [m] (surge, sway, heave) or [deg] (roll, pitch, yaw)
  double duration = 0.0;               // [s]; 0: 8 predicted periods of the DOF
  double timeStep = 0.01;              // hull integration step [s]
  double sampleInterval = 0.1;         // CSV and analysis sampling [s]
  bool nonlinearHydrostatics = false;  // exact submerged volume instead of the linear matrix
  bool singleDof = false;              // lock every other DOF
  double dragCoefficient = 1.0;        // Morison Cd of the hull strips [-]
  double keelDragCoefficient = 0.0;    // axial Cd of the keel disc [-]
  double springStiffness = 0.0;        // [N/m]; 0: from the design (surge period)
  double yawStiffness = 0.0;           // [N m/rad]; 0: from the design
  std::string wamitRoot;               // ROOT.1 / ROOT.hst instead of strip theory (empty: none)
  double wamitLength = 1.0;            // WAMIT ULEN [m]
  double radiationSampleInterval = hydro::kDefaultRadiationSampleInterval;  // [s]
  double radiationMemory = hydro::kDefaultRadiationMemory;                  // [s]
  SparMooring mooring = SparMooring::Spring;
  bool mooringChosen = false;  // `mooring` given explicitly: an error for a floater without a MoorDyn mooring
  double mooringSettle = 60.0;  // lumped-mass lines relaxed at the offset pose first [s]
};

struct FreeDecayResult {
  std::string floaterName;           // the definition's name (the design's: "Arctic Spar (design)")
  double mass = 0.0;                 // [kg]
  double centreOfGravityZ = 0.0;     // [m]
  double mooringSurgeStiffness = 0.0;  // K11 at rest (stand-in: its spring) [N/m]
  std::string mooringDescription;    // what moored it, for the log
  ArcticSparDesign design;           // the built-in design path only
  double mooringVerticalLoad = 0.0;  // at rest [N]
  hydro::DecayEstimate estimate;
  double shortestPeriod = 0.0;   // of the linear model over the six DOFs (the dt advice) [s]
  double predictedPeriod = 0.0;  // linear prediction for the DOF (design, or FloaterModel::naturalPeriods) [s]
  double paperPeriod = 0.0;      // published period: Table 2, or the floater file's [reference] (0: none) [s]
  std::string paperSource;
  double duration = 0.0;         // asked for [s]
  double simulated = 0.0;        // reached (less than duration after SIGINT/SIGTERM) [s]
  long samples = 0;
};

// The free decay as a stepped scene (runtime/stepped_scene.h): `icebond run free-decay` runs it in the
// one loop (progress, checkpoints, SIGINT/SIGTERM, resume, the health check); runFreeDecay() steps it
// to its end in memory.
class FreeDecayScene final : public SteppedScene {
 public:
  // Builds the world and hull of a set-up (checks it; fills result()'s set-up fields).
  void prepare(const FreeDecaySetup& setup, std::ostream* log);
  void openCsv(const std::filesystem::path& file, bool append);
  // The estimate from the samples so far.
  const FreeDecayResult& finish();

  void build(const RunContext& ctx) override;
  void openOutputs(const RunContext&, bool append) override { openCsv(m_outDir / "timeseries.csv", append); }
  double timeStep() const override { return m_setup.timeStep; }
  double duration() const override { return m_result.duration; }
  double outputInterval() const override { return m_setup.sampleInterval; }
  double time() const override { return m_world->time(); }
  void step() override { m_world->step(); }
  void record(long stepsInInterval) override;
  void checkHealth() const override;
  std::vector<std::filesystem::path> growingOutputs() const override { return {m_csvPath}; }
  void flushOutputs() override {
    if (m_csv) m_csv->flush();
  }
  void writeSummary(const RunContext& ctx, bool complete) override;
  // exit 4 when the run reached its end without 2 up-crossings: nothing measured
  int completedExitCode() const override { return m_result.estimate.valid() ? 0 : 4; }
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

 private:
  FreeDecaySetup m_setup;
  FreeDecayResult m_result;
  std::filesystem::path m_outDir, m_csvPath;
  std::unique_ptr<btx::IceWorld> m_world;
  btx::HullBody* m_hull = nullptr;
  std::optional<CsvWriter> m_csv;
  std::vector<double> m_row, m_times, m_signal;  // m_signal: the DOF's motion (m or deg) at m_times
  double m_toOut = 1.0;
};

// Runs the free decay; csvPath empty: no CSV.
FreeDecayResult runFreeDecay(const FreeDecaySetup& setup, const std::string& csvPath = "",
                             std::ostream* log = nullptr, bool quiet = true);

// "surge".."yaw" -> 0..5 (ParameterError naming 'dof' otherwise).
int dofIndex(const std::string& name);
const char* dofName(int dof);

}  // namespace icebond::scenes
