#include "mooring/catenary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/validation.h"

namespace icebond::mooring {

void CatenaryLine::validate() const {
  requirePositive("unstretchedLength [m]", unstretchedLength);
  requirePositive("submergedWeightPerLength [N/m]", submergedWeightPerLength);
  requirePositive("axialStiffness EA [N]", axialStiffness);
  requireRange("seabedFrictionCoefficient C_B [-]", seabedFrictionCoefficient, 0.0, true, 10.0, true);
  requireRange("maximumStrain [-]", maximumStrain, 0.0, false, 10.0, true);
}

double CatenarySolution::topTension() const { return std::hypot(horizontalForce, verticalForce); }

namespace {

// True where the contact equations (4-3, 4-4) apply.
bool touchesSeabed(const CatenaryLine& line, double verticalForce) {
  return line.anchorOnSeabed && verticalForce < line.submergedWeightPerLength * line.unstretchedLength;
}

}  // namespace

Eigen::Vector2d catenarySpans(const CatenaryLine& line, double h, double v) {
  const double L = line.unstretchedLength, w = line.submergedWeightPerLength, ea = line.axialStiffness;
  const double vh = v / h;
  if (!touchesSeabed(line, v)) {
    // Eq. 4-1, 4-2: fully suspended; anchor vertical force V - wL.
    const double va = v - w * L, vah = va / h;
    const double x = h / w * (std::asinh(vh) - std::asinh(vah)) + h * L / ea;
    const double z = h / w * (std::sqrt(1 + vh * vh) - std::sqrt(1 + vah * vah)) + (v * L - 0.5 * w * L * L) / ea;
    return {x, z};
  }
  // Eq. 4-3, 4-4: grounded length L_B = L - V/w, friction C_B on the grounded part.
  const double lb = L - v / w;
  const double cb = line.seabedFrictionCoefficient;
  double x = lb + h / w * std::asinh(vh) + h * L / ea;
  if (cb > 0) {
    const double slack = lb - h / (cb * w);  // length near the anchor carrying no tension
    x += cb * w / (2 * ea) * (-lb * lb + slack * std::max(slack, 0.0));
  }
  const double z = h / w * (std::sqrt(1 + vh * vh) - 1) + v * v / (2 * ea * w);
  return {x, z};
}

Eigen::Matrix2d catenarySpanJacobian(const CatenaryLine& line, double h, double v) {
  const double L = line.unstretchedLength, w = line.submergedWeightPerLength, ea = line.axialStiffness;
  const double vh = v / h, sv = std::sqrt(1 + vh * vh);
  Eigen::Matrix2d j;
  if (!touchesSeabed(line, v)) {
    const double vah = (v - w * L) / h, sa = std::sqrt(1 + vah * vah);
    j(0, 0) = (std::asinh(vh) - std::asinh(vah)) / w - (vh / sv - vah / sa) / w + L / ea;
    j(0, 1) = (1 / sv - 1 / sa) / w;
    j(1, 0) = (1 / sv - 1 / sa) / w;
    j(1, 1) = (vh / sv - vah / sa) / w + L / ea;
    return j;
  }
  const double lb = L - v / w, cb = line.seabedFrictionCoefficient;
  j(0, 0) = std::asinh(vh) / w - vh / sv / w + L / ea;
  j(0, 1) = -1 / w + 1 / (w * sv);
  if (cb > 0) {
    const double slack = lb - h / (cb * w);
    if (slack > 0) {
      // friction term = (-L_B H + H^2 / (2 C_B w)) / EA
      j(0, 0) += (-lb + h / (cb * w)) / ea;
      j(0, 1) += h / (w * ea);
    } else {
      // friction term = -C_B w L_B^2 / (2 EA)
      j(0, 1) += cb * lb / ea;
    }
  }
  j(1, 0) = (1 / sv - 1) / w;
  j(1, 1) = vh / sv / w + v / (ea * w);
  return j;
}

CatenarySolution solveCatenary(const CatenaryLine& line, double x, double z) {
  line.validate();
  requirePositive("catenary horizontal span (anchor to fairlead) [m]", x);
  requirePositive("catenary vertical span (fairlead height above anchor) [m]", z);
  const double L = line.unstretchedLength, w = line.submergedWeightPerLength;
  const double chord = std::hypot(x, z);
  // a line needing more than maximumStrain to reach is too short
  const double shortest = chord / (1.0 + line.maximumStrain);
  if (L < shortest) {
    std::ostringstream s;
    s.precision(10);
    s << "parameter 'unstretchedLength [m]' = " << L << " is out of range: the line is too short to reach from "
      << "anchor to fairlead (distance " << chord << " m, maximumStrain " << line.maximumStrain << "); allowed ["
      << shortest << ", inf)";
    throw ParameterError(s.str());
  }
  // with the anchor on the seabed the line must be able to lie straight: grounded part along the
  // span, suspended part at least as long as the height; otherwise it would pile up slack (H = 0)
  if (line.anchorOnSeabed && L >= x + z) {
    std::ostringstream s;
    s.precision(10);
    s << "parameter 'unstretchedLength [m]' = " << L << " is out of range: the line is too long to hang as a "
      << "catenary from an anchor on the seabed (horizontal span " << x << " m + height " << z
      << " m); allowed (" << shortest << ", " << x + z << ")";
    throw ParameterError(s.str());
  }
  // initial guess (Peyrot & Goulois 1979)
  double lambda;
  if (L <= chord)
    lambda = 0.2;
  else
    lambda = std::sqrt(3.0 * ((L * L - z * z) / (x * x) - 1.0));
  double h = std::max(std::abs(0.5 * w * x / lambda), 1e-6 * w * L);
  double v = 0.5 * w * (z / std::tanh(lambda) + L);
  const double tol = 1e-11 * std::max(chord, 1.0);
  CatenarySolution sol;
  for (int it = 1; it <= 200; ++it) {
    const Eigen::Vector2d r = catenarySpans(line, h, v) - Eigen::Vector2d(x, z);
    sol.iterations = it;
    if (r.cwiseAbs().maxCoeff() < tol) break;
    const Eigen::Matrix2d j = catenarySpanJacobian(line, h, v);
    Eigen::Vector2d step = -j.partialPivLu().solve(r);
    // keep H positive and the step bounded (damped Newton)
    double scale = 1.0;
    if (h + step(0) <= 0) scale = std::min(scale, 0.5 * h / std::abs(step(0)));
    const double vLimit = 0.5 * (std::abs(v) + w * L);
    if (std::abs(step(1)) > vLimit) scale = std::min(scale, vLimit / std::abs(step(1)));
    h += scale * step(0);
    v += scale * step(1);
    if (!std::isfinite(h) || !std::isfinite(v)) break;
    if (it == 200) {
      std::ostringstream s;
      s << "catenary did not converge (L = " << L << " m, x = " << x << " m, z = " << z << " m, residual "
        << r.norm() << " m)";
      throw std::runtime_error(s.str());
    }
  }
  if (!std::isfinite(h) || !std::isfinite(v) || h <= 0)
    throw std::runtime_error("catenary solution is not finite or has H <= 0");
  sol.horizontalForce = h;
  sol.verticalForce = v;
  if (touchesSeabed(line, v)) {
    sol.groundedLength = L - v / w;
    sol.anchorHorizontalForce = std::max(h - line.seabedFrictionCoefficient * w * sol.groundedLength, 0.0);
    sol.anchorVerticalForce = 0.0;
  } else {
    sol.groundedLength = 0.0;
    sol.anchorHorizontalForce = h;
    sol.anchorVerticalForce = v - w * L;
  }
  return sol;
}

Eigen::Matrix2d catenaryForceJacobian(const CatenaryLine& line, const CatenarySolution& s) {
  return catenarySpanJacobian(line, s.horizontalForce, s.verticalForce).inverse();
}

void catenaryShape(const CatenaryLine& line, const CatenarySolution& sol, const std::vector<double>& arc,
                   std::vector<double>& xs, std::vector<double>& zs, std::vector<double>* tension) {
  const double w = line.submergedWeightPerLength, ea = line.axialStiffness, h = sol.horizontalForce;
  const double cb = line.seabedFrictionCoefficient;
  const double lb = sol.groundedLength;
  xs.resize(arc.size());
  zs.resize(arc.size());
  if (tension) tension->resize(arc.size());
  // grounded part: tension T(s) = max(H - C_B w (L_B - s), 0); stretch = integral of T / EA
  const double slackEnd = cb > 0 ? std::max(lb - h / (cb * w), 0.0) : 0.0;
  auto groundedStretch = [&](double s) {
    if (s <= slackEnd) return 0.0;
    // integral from slackEnd to s of (H - C_B w (L_B - t)) dt / EA
    const double a = h - cb * w * lb;  // tension extrapolated to t = 0
    return (a * (s - slackEnd) + 0.5 * cb * w * (s * s - slackEnd * slackEnd)) / ea;
  };
  const double va = sol.verticalForce - w * line.unstretchedLength;  // anchor vertical (suspended case)
  for (std::size_t k = 0; k < arc.size(); ++k) {
    const double s = std::clamp(arc[k], 0.0, line.unstretchedLength);
    if (lb > 0) {
      if (s <= lb) {
        xs[k] = s + groundedStretch(s);
        zs[k] = 0.0;
        if (tension) (*tension)[k] = std::max(h - cb * w * (lb - s), 0.0);
      } else {
        const double u = s - lb, vu = w * u / h;
        xs[k] = lb + groundedStretch(lb) + h / w * std::asinh(vu) + h * u / ea;
        zs[k] = h / w * (std::sqrt(1 + vu * vu) - 1) + w * u * u / (2 * ea);
        if (tension) (*tension)[k] = std::hypot(h, w * u);
      }
    } else {
      const double vah = va / h, vs = (va + w * s) / h;
      xs[k] = h / w * (std::asinh(vs) - std::asinh(vah)) + h * s / ea;
      zs[k] = h / w * (std::sqrt(1 + vs * vs) - std::sqrt(1 + vah * vah)) + (va * s + 0.5 * w * s * s) / ea;
      if (tension) (*tension)[k] = std::hypot(h, va + w * s);
    }
  }
}

}  // namespace icebond::mooring
