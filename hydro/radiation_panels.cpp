// The radiation solver's geometry: its options, the wetted meridian of a hull profile, and the
// meridian cut into panels (hydro/axisymmetric_radiation.h).
#include <algorithm>
#include <cmath>
#include <string>

#include "common/validation.h"
#include "hydro/axisymmetric_radiation.h"

namespace icebond::hydro {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

void AxisymmetricRadiationOptions::validate() const {
  requireRange("water-density", waterDensity, 1.0, true, 2000.0, true);
  requireRange("gravity", gravity, 0.0, false, 100.0, true);
  if (!(waterDepth > 0.0))
    throw ParameterError("parameter 'water-depth' = " + std::to_string(waterDepth) +
                         " is out of range: allowed (0, inf] (inf: deep water)");
  requirePositive("panel-size", panelSize);
  requireRange("waterline-panel-size", waterlinePanelSize, 0.0, true, panelSize, true);
}

std::vector<MeridianPoint> wettedMeridian(const HullProfile& profile) {
  const auto& st = profile.stations();
  if (!(profile.bottom() < 0.0 && profile.top() > 0.0))
    throw ParameterError("hull profile: spans z = [" + std::to_string(profile.bottom()) + ", " +
                         std::to_string(profile.top()) +
                         "] m; the radiation solver needs a keel below and a top "
                         "above the waterline z = 0");
  std::vector<MeridianPoint> m;
  m.push_back({profile.radiusAt(0.0), 0.0});
  for (std::size_t i = st.size(); i-- > 0;)
    if (st[i].z < 0.0) m.push_back({st[i].radius, st[i].z});
  m.push_back({0.0, profile.bottom()});
  return m;
}


void AxisymmetricRadiationSolver::buildPanels(const std::vector<MeridianPoint>& mer) {
  const double big = m_options.panelSize;
  const double small = m_options.waterlinePanelSize > 0.0 ? m_options.waterlinePanelSize : 0.25 * big;
  constexpr double growth = 0.25;  // panel length grows by at most this fraction of the distance
  // refinement points: the waterline and the sharp corners (turning angle > 15 degrees)
  std::vector<MeridianPoint> refine{mer.front()};
  for (std::size_t i = 1; i + 1 < mer.size(); ++i) {
    const double ax = mer[i].r - mer[i - 1].r, az = mer[i].z - mer[i - 1].z;
    const double bx = mer[i + 1].r - mer[i].r, bz = mer[i + 1].z - mer[i].z;
    const double c = (ax * bx + az * bz) / (std::hypot(ax, az) * std::hypot(bx, bz));
    if (c < std::cos(15.0 * kPi / 180.0)) refine.push_back(mer[i]);
  }
  auto sizeAt = [&](double r, double z) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& p : refine) d = std::min(d, std::hypot(r - p.r, z - p.z));
    return std::min(big, small + growth * d);
  };
  auto panelsAlong = [&](const std::vector<MeridianPoint>& line, std::vector<Panel>& panels) {
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const MeridianPoint a = line[i], b = line[i + 1];
      const double len = std::hypot(b.r - a.r, b.z - a.z);
      std::vector<double> s{0.0};
      while (s.back() < len) {
        const double t = s.back() / len;
        s.push_back(s.back() + sizeAt(a.r + t * (b.r - a.r), a.z + t * (b.z - a.z)));
      }
      if (s.size() > 2 && s.back() - len > 0.5 * (s.back() - s[s.size() - 2]))
        s.pop_back();  // merge a sliver
      const double scale = len / s.back();
      // outward normal (into the fluid): the meridian runs from the waterline down to the axis, fluid on its
      // right
      const double tr = (b.r - a.r) / len, tz = (b.z - a.z) / len;
      const double nr = -tz, nz = tr;
      for (std::size_t k = 0; k + 1 < s.size(); ++k) {
        const double t0 = s[k] * scale / len, t1 = s[k + 1] * scale / len;
        Panel p;
        p.r0 = a.r + t0 * (b.r - a.r);
        p.z0 = a.z + t0 * (b.z - a.z);
        p.r1 = a.r + t1 * (b.r - a.r);
        p.z1 = a.z + t1 * (b.z - a.z);
        p.rc = 0.5 * (p.r0 + p.r1);
        p.zc = 0.5 * (p.z0 + p.z1);
        p.length = std::hypot(p.r1 - p.r0, p.z1 - p.z0);
        p.nr = nr;
        p.nz = nz;
        panels.push_back(p);
      }
    }
  };
  panelsAlong(mer, m_panels);
  // the lid: z = 0 from the waterline to the axis, graded the same way (its normal, -z, is not used)
  if (m_options.removeIrregularFrequencies) panelsAlong({mer.front(), {0.0, 0.0}}, m_lid);
  const std::size_t n = m_panels.size();
  m_nHeave.resize(n);
  m_nSurge.resize(n);
  m_nPitch.resize(n);
  m_weight.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = m_panels[i];
    m_nHeave(i) = p.nz;
    m_nSurge(i) = p.nr;
    m_nPitch(i) = p.zc * p.nr - p.rc * p.nz;
    m_weight(i) = p.rc * p.length;  // int rho ds over a straight panel
  }
}


}  // namespace icebond::hydro
