#include "hydro/radiation_memory.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/validation.h"

namespace icebond::hydro {

double retardationValue(const std::vector<double>& omegaIn, const std::vector<double>& bIn, double t) {
  if (omegaIn.size() != bIn.size())
    throw ParameterError("retardation: frequency and damping tables differ in length");
  // B taken as piecewise linear through (0, 0) (when absent) and the table
  auto segment = [t](double w0, double b0, double w1, double b1) {
    const double h = w1 - w0;
    if (h <= 0) return 0.0;
    if (std::abs(t) * h < 1e-3) {
      // short segment or small t: 4-point Gauss (integrand smooth)
      static const double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
      static const double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};
      double s = 0.0;
      for (int q = 0; q < 4; ++q) {
        const double u = 0.5 * (1 + x[q]);
        s += w[q] * 0.5 * (b0 + (b1 - b0) * u) * std::cos((w0 + h * u) * t);
      }
      return s * h;
    }
    // exact: int (p + q w) cos(w t) dw = (p + q w) sin(w t)/t + q cos(w t)/t^2
    const double q = (b1 - b0) / h;
    const double at1 = b1 * std::sin(w1 * t) / t + q * std::cos(w1 * t) / (t * t);
    const double at0 = b0 * std::sin(w0 * t) / t + q * std::cos(w0 * t) / (t * t);
    return at1 - at0;
  };
  double sum = 0.0;
  if (!omegaIn.empty() && omegaIn.front() > 0) sum += segment(0.0, 0.0, omegaIn.front(), bIn.front());
  for (std::size_t k = 1; k < omegaIn.size(); ++k)
    sum += segment(omegaIn[k - 1], bIn[k - 1], omegaIn[k], bIn[k]);
  return 2.0 / M_PI * sum;
}

RetardationFunction::RetardationFunction(double sampleInterval, std::vector<Matrix6d> samples)
    : m_interval(sampleInterval), m_samples(std::move(samples)) {
  requirePositive("radiation-sample-interval", sampleInterval);
  if (m_samples.size() < 2) throw ParameterError("retardation function: needs at least 2 samples");
}

RetardationFunction RetardationFunction::fromDamping(const std::vector<double>& omega,
                                                     const std::vector<Matrix6d>& damping,
                                                     double sampleInterval, double duration) {
  requireRange("radiation-sample-interval", sampleInterval, 0.0, false, 10.0, true);
  requireRange("radiation-memory", duration, sampleInterval, true, 1e4, true);
  if (omega.size() != damping.size() || omega.empty())
    throw ParameterError("retardation function: need matching, non-empty frequency and damping tables");
  for (std::size_t k = 1; k < omega.size(); ++k)
    if (!(omega[k] > omega[k - 1]))
      throw ParameterError("retardation function: frequencies must ascend strictly");
  const std::size_t n = std::size_t(std::floor(duration / sampleInterval + 1e-9)) + 1;
  std::vector<Matrix6d> k(n, Matrix6d::Zero());
  std::vector<double> b(omega.size());
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      bool any = false;
      for (std::size_t f = 0; f < omega.size(); ++f) {
        b[f] = damping[f](i, j);
        any = any || b[f] != 0.0;
      }
      if (!any) continue;
      for (std::size_t s = 0; s < n; ++s) k[s](i, j) = retardationValue(omega, b, double(s) * sampleInterval);
    }
  return RetardationFunction(sampleInterval, std::move(k));
}

Matrix6d RetardationFunction::damping(double omega) const {
  Matrix6d s = Matrix6d::Zero();
  for (std::size_t k = 0; k < m_samples.size(); ++k) {
    const double w = (k == 0 || k + 1 == m_samples.size()) ? 0.5 : 1.0;
    s += w * m_samples[k] * std::cos(omega * k * m_interval);
  }
  return s * m_interval;
}

Matrix6d RetardationFunction::addedMassMinusInfinite(double omega) const {
  requirePositive("omega", omega);
  Matrix6d s = Matrix6d::Zero();
  for (std::size_t k = 0; k < m_samples.size(); ++k) {
    const double w = (k == 0 || k + 1 == m_samples.size()) ? 0.5 : 1.0;
    s += w * m_samples[k] * std::sin(omega * k * m_interval);
  }
  return -s * m_interval / omega;
}

RadiationMemory::RadiationMemory(RetardationFunction kernel) : m_kernel(std::move(kernel)) {
  if (m_kernel.size() < 2) throw ParameterError("radiation memory: empty retardation function");
  double peak = 0.0;
  for (std::size_t k = 0; k < m_kernel.size(); ++k)
    peak = std::max(peak, m_kernel.sample(k).cwiseAbs().maxCoeff());
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double m = 0.0;
      for (std::size_t k = 0; k < m_kernel.size(); ++k) m = std::max(m, std::abs(m_kernel.sample(k)(i, j)));
      if (m > 1e-12 * peak && m > 0) m_pairs.emplace_back(i, j);
    }
  m_history.assign(m_kernel.size(), Vector6d::Zero());
}

void RadiationMemory::pushSample(double time, const Vector6d& velocity) {
  const std::size_t n = m_history.size();
  m_head = (m_head + 1) % n;
  m_history[m_head] = velocity;
  ++m_samplesTaken;
  m_lastSampleTime = time;
  // trapezoid over the stored history; the oldest stored sample gets half weight
  const std::size_t m = std::min<std::size_t>(n, std::size_t(m_samplesTaken));
  Vector6d f = Vector6d::Zero();
  for (std::size_t k = 0; k < m; ++k) {
    const double w = (k == 0 || k + 1 == m) ? 0.5 : 1.0;
    const Vector6d& v = m_history[(m_head + n - k) % n];
    const Matrix6d& kk = m_kernel.sample(k);
    for (const auto& [i, j] : m_pairs) f(i) += w * kk(i, j) * v(j);
  }
  m_previousForce = m_samplesTaken > 1 ? m_force : Vector6d(-f * m_kernel.sampleInterval());
  m_force = -f * m_kernel.sampleInterval();
}

Vector6d RadiationMemory::wrench(const HullState& state) {
  if (m_samplesTaken == 0) return Vector6d::Zero();
  const double dtS = m_kernel.sampleInterval();
  const double a = std::clamp((state.time - m_lastSampleTime) / dtS, 0.0, 1.0);
  m_lastWrench = m_force + a * (m_force - m_previousForce);
  return m_lastWrench;
}

void RadiationMemory::advance(const HullState& start, const HullState& end, double dt) {
  (void)dt;
  const double dtS = m_kernel.sampleInterval();
  if (m_samplesTaken == 0) pushSample(start.time, start.velocity);
  const double span = end.time - start.time;
  while (m_lastSampleTime + dtS <= end.time + 1e-9 * dtS) {
    const double ts = m_lastSampleTime + dtS;
    const double a = span > 0 ? std::clamp((ts - start.time) / span, 0.0, 1.0) : 1.0;
    pushSample(ts, (1.0 - a) * start.velocity + a * end.velocity);
  }
}

void RadiationMemory::saveState(StateWriter& out) const {
  out.tag("radiation-memory");
  out.writeVector(m_history);
  out.write(std::uint64_t(m_head));
  out.write(std::int64_t(m_samplesTaken));
  out.write(m_lastSampleTime);
  out.write(m_force);
  out.write(m_previousForce);
  out.write(m_lastWrench);
}

void RadiationMemory::loadState(StateReader& in) {
  in.expectTag("radiation-memory");
  const std::size_t length = m_history.size();
  in.readVector(m_history);
  if (m_history.size() != length)
    throw CheckpointError("checkpoint does not match the scene: the radiation memory's history length differs");
  m_head = std::size_t(in.read<std::uint64_t>());
  if (length && m_head >= length) throw CheckpointError("checkpoint is corrupt: radiation history head out of range");
  m_samplesTaken = long(in.read<std::int64_t>());
  in.read(m_lastSampleTime);
  in.read(m_force);
  in.read(m_previousForce);
  in.read(m_lastWrench);
}

}  // namespace icebond::hydro
