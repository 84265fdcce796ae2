#pragma once
// Radiation memory of the Cummins equation (Cummins 1962, "The impulse response function and ship
// motions", Schiffstechnik 9; Ogilvie 1964; DESIGN.md section 4):
//   F_rad(t) = - int_0^t K(t - tau) xdot(tau) dtau,   K(t) = (2/pi) int_0^inf B(omega) cos(omega t) domega,
// and the frequency-domain coefficients it reproduces under harmonic motion (Ogilvie 1964):
//   B(omega) = int_0^inf K(t) cos(omega t) dt,   A(omega) = A_inf - (1/omega) int_0^inf K(t) sin(omega t) dt.
// K is computed from a table of B(omega) taken as piecewise linear in omega (zero beyond the last
// frequency, B(0) = 0 prepended when absent), transformed exactly segment by segment, so a coarse
// frequency grid does not alias K. The convolution runs on its own sample interval (trapezoid rule
// over a fixed memory length, velocity history in a ring buffer allocated once): its cost per second
// of simulated time does not depend on the integrator's time step. Between samples the force is
// extrapolated linearly from the last two samples (second-order accurate in the interval).
#include <array>
#include <utility>
#include <vector>

#include "hydro/hull_load.h"

namespace icebond::hydro {

// Defaults of the kernel's sample interval and memory length [s], one place for every scene. 200 s:
// a damping table cut below the irregular frequency (the BEM's) leaves a slowly decaying
// sin(w_max t)/t ring in K, and 60 s changed the Arctic Spar's pitch damping by 15 % (docs/hydro.md §14).
inline constexpr double kDefaultRadiationSampleInterval = 0.05;
inline constexpr double kDefaultRadiationMemory = 200.0;

// K(t) of one coefficient from B(omega) (piecewise-linear table, ascending omega) [SI / s].
double retardationValue(const std::vector<double>& omega, const std::vector<double>& damping, double t);

class RetardationFunction {
 public:
  RetardationFunction() = default;
  // From the tabulated 6x6 B(omega) (e.g. WAMIT .1). sampleInterval and duration in [s].
  static RetardationFunction fromDamping(const std::vector<double>& omega,
                                         const std::vector<Matrix6d>& damping, double sampleInterval,
                                         double duration);
  // Directly from samples K(k dt), k = 0..n-1 (tests, state-space experiments).
  RetardationFunction(double sampleInterval, std::vector<Matrix6d> samples);

  double sampleInterval() const { return m_interval; }  // [s]
  std::size_t size() const { return m_samples.size(); }
  const Matrix6d& sample(std::size_t k) const { return m_samples[k]; }  // K(k dt) [N/m ...]
  // Frequency-domain coefficients the truncated kernel reproduces (Ogilvie), by trapezoid over the samples.
  Matrix6d damping(double omega) const;                 // B(omega)
  Matrix6d addedMassMinusInfinite(double omega) const;  // A(omega) - A_inf

 private:
  double m_interval = 0.0;          // [s]
  std::vector<Matrix6d> m_samples;  // K at t = k interval
};

class RadiationMemory final : public HullLoad {
 public:
  explicit RadiationMemory(RetardationFunction kernel);
  std::string name() const override { return "radiation-memory"; }
  Vector6d wrench(const HullState& state) override;
  void advance(const HullState& start, const HullState& end, double dt) override;
  std::vector<std::string> columns() const override {
    return {"radiation_Fx_N", "radiation_Fz_N", "radiation_My_Nm"};
  }
  std::vector<double> values() const override { return {m_force(0), m_force(2), m_force(4)}; }
  const RetardationFunction& kernel() const { return m_kernel; }
  long samplesTaken() const { return m_samplesTaken; }
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

 private:
  void pushSample(double time, const Vector6d& velocity);

  RetardationFunction m_kernel;
  std::vector<std::pair<int, int>> m_pairs;  // (i, j) with a non-negligible K_ij
  std::vector<Vector6d> m_history;           // ring buffer of velocity samples [m/s, rad/s], newest at m_head
  std::size_t m_head = 0;
  long m_samplesTaken = 0;
  double m_lastSampleTime = 0.0;                // [s]
  Vector6d m_force = Vector6d::Zero();          // at the last sample [N, N m]
  Vector6d m_previousForce = Vector6d::Zero();  // one sample earlier [N, N m]
  Vector6d m_lastWrench = Vector6d::Zero();
};

}  // namespace icebond::hydro
