#include "ice/ice_sheet.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <string>

#include "ice/bond_system.h"
#include "ice/particle_system.h"
#include "common/validation.h"

namespace icebond::ice {

double sheetParticleDiameter(double thickness, int layers) {
  requirePositive("thickness", thickness);
  requireRange("layers", layers, 1, true, 1000, true);
  return thickness / (1.0 + (layers - 1) * std::sqrt(2.0 / 3.0));
}

void IceSheetSpec::validate() const {
  requireRange("thickness", thickness, 0.0, false, 1e3, true);
  requireRange("layers", layers, 1, true, 1000, true);
  requireRange("touch tolerance", touchTolerance, 0.0, true, 0.1, true);
  if (polygon.empty() || polygon.size() < 3) {
    if (!polygon.empty()) throw ParameterError("parameter 'polygon' has " + std::to_string(polygon.size()) +
                                               " vertices: allowed 0 or >= 3");
    requireRange("perRow", perRow, 0, true, 1e8, true);
    requireRange("rows", rows, 0, true, 1e8, true);
    const double d = sheetParticleDiameter(thickness, layers);
    if (perRow == 0 || cutToBox) requireRange("length", lengthX, d, true, 1e7, true);
    if (rows == 0 || cutToBox) requireRange("width", widthY, d, true, 1e7, true);
  }
  bond.validate();
}

namespace {

bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, double x, double y) {
  bool in = false;
  for (std::size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++) {
    const Eigen::Vector2d& p = poly[a];
    const Eigen::Vector2d& q = poly[b];
    if ((p.y() > y) != (q.y() > y) && x < (q.x() - p.x()) * (y - p.y()) / (q.y() - p.y()) + p.x()) in = !in;
  }
  return in;
}

// Touching pairs (i < j) among n points: a uniform grid of cell size `reach`, built once;
// forEachPair visits the pairs sorted by (i, j) without storing them (a 10^6-particle sheet has
// 5e6 bonds: a pair list would be 40 MB on top of the bonds at the set-up's peak). Separations go
// through the periodic box (minimum image), so a sheet that spans a periodic width is bonded across
// its seam.
class TouchingPairs {
 public:
  TouchingPairs(const Eigen::Vector3d* x, std::size_t n, double reach, const PeriodicBox& box)
      : m_x(x), m_n(n), m_reach2(reach * reach), m_box(box) {
    if (n == 0) return;
    m_lo = m_hi = wrapped(x[0]);
    for (std::size_t i = 0; i < n; ++i) {
      m_lo = m_lo.cwiseMin(wrapped(x[i]));
      m_hi = m_hi.cwiseMax(wrapped(x[i]));
    }
    for (int d = 0; d < 3; ++d) {
      m_cells[d] = std::max(1, int(std::floor((m_hi[d] - m_lo[d]) / reach)) + 1);
      m_size[d] = reach;
    }
    for (int d = 0; d < 2; ++d) {
      if (!(d == 0 ? box.periodicX : box.periodicY)) continue;
      const double length = d == 0 ? box.lengthX() : box.lengthY();
      m_lo[d] = box.lower[d];
      const int c = int(std::floor(length / reach));
      m_cells[d] = c >= 3 ? c : 1;  // fewer than 3 cells: one cell along the axis, every pair compared
      m_wrap[d] = c >= 3;
      m_size[d] = length / m_cells[d];
    }
    const std::size_t nc = std::size_t(m_cells[0]) * m_cells[1] * m_cells[2];
    m_start.assign(nc + 1, 0);
    m_sorted.resize(n);
    std::vector<std::uint32_t> cellIndex(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d p = wrapped(x[i]);
      cellIndex[i] = std::uint32_t(cellOf(p, 0) + std::size_t(m_cells[0]) * (cellOf(p, 1) + std::size_t(m_cells[1]) * cellOf(p, 2)));
      ++m_start[cellIndex[i] + 1];
    }
    for (std::size_t c = 0; c < nc; ++c) m_start[c + 1] += m_start[c];
    std::vector<std::uint32_t> fill(m_start.begin(), m_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) m_sorted[fill[cellIndex[i]]++] = std::uint32_t(i);
  }

  template <class Visit>
  void forEachPair(Visit&& visit) const {
    std::vector<std::uint32_t> row;  // partners j > i of one i, sorted
    for (std::size_t i = 0; i < m_n; ++i) {
      const Eigen::Vector3d& xi = m_x[i];
      const Eigen::Vector3d wi = wrapped(xi);
      int nx[3], ny[3], nz[3];
      const int cx = neighbourCells(cellOf(wi, 0), 0, nx), cy = neighbourCells(cellOf(wi, 1), 1, ny),
                cz = neighbourCells(cellOf(wi, 2), 2, nz);
      row.clear();
      for (int a = 0; a < cz; ++a)
        for (int b = 0; b < cy; ++b)
          for (int c = 0; c < cx; ++c) {
            const std::size_t cell = std::size_t(nx[c]) + std::size_t(m_cells[0]) * (std::size_t(ny[b]) + std::size_t(m_cells[1]) * nz[a]);
            for (std::uint32_t k = m_start[cell]; k < m_start[cell + 1]; ++k) {
              const std::uint32_t j = m_sorted[k];
              if (j > i && m_box.minimumImage(m_x[j] - xi).squaredNorm() <= m_reach2) row.push_back(j);
            }
          }
      std::sort(row.begin(), row.end());
      for (std::uint32_t j : row) visit(std::uint32_t(i), j);
    }
  }

 private:
  Eigen::Vector3d wrapped(Eigen::Vector3d p) const {
    m_box.wrap(p);
    return p;
  }
  int cellOf(const Eigen::Vector3d& p, int d) const {
    return std::clamp(int(std::floor((p[d] - m_lo[d]) / m_size[d])), 0, m_cells[d] - 1);
  }
  // the cells c - 1 .. c + 1 along axis d (wrapped on periodic axes, each once)
  int neighbourCells(int c, int d, int* list) const {
    int count = 0;
    for (int k = c - 1; k <= c + 1; ++k) {
      int m = k;
      if (m_wrap[d]) m = (k + m_cells[d]) % m_cells[d];
      else if (k < 0 || k >= m_cells[d]) continue;
      bool seen = false;
      for (int q = 0; q < count; ++q) seen = seen || list[q] == m;
      if (!seen) list[count++] = m;
    }
    return count;
  }
  const Eigen::Vector3d* m_x;
  std::size_t m_n;
  double m_reach2;
  PeriodicBox m_box;
  Eigen::Vector3d m_lo = Eigen::Vector3d::Zero(), m_hi = Eigen::Vector3d::Zero();
  int m_cells[3] = {1, 1, 1};
  double m_size[3] = {1, 1, 1};
  bool m_wrap[3] = {false, false, false};
  std::vector<std::uint32_t> m_start, m_sorted;  // cell ranges, particles by cell
};

}  // namespace

double floatingBottom(const std::vector<Eigen::Vector3d>& rel, double r, double iceDensity, double waterDensity,
                      double waterLevel) {
  requirePositive("ice density", iceDensity);
  requirePositive("water density", waterDensity);
  if (iceDensity >= waterDensity)
    throw ParameterError("ice density " + std::to_string(iceDensity) + " kg/m^3 must be below the water density " +
                         std::to_string(waterDensity) + " kg/m^3 for the sheet to float");
  const double sphere = 4.0 / 3.0 * M_PI * r * r * r;
  const double target = double(rel.size()) * sphere * iceDensity / waterDensity;  // displaced volume [m^3]
  double top = 0.0;
  for (const auto& p : rel) top = std::max(top, p.z() + r);
  auto submerged = [&](double bottom) {
    double v = 0.0;
    for (const auto& p : rel) v += sphereCapVolume(r, waterLevel - (bottom + p.z() - r));
    return v;
  };
  double lo = waterLevel - top, hi = waterLevel;  // fully submerged .. fully dry
  for (int it = 0; it < 200 && hi - lo > 1e-13 * std::max(1.0, top); ++it) {
    const double mid = 0.5 * (lo + hi);
    (submerged(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

IceSheetInfo buildIceSheet(ParticleSystem& system, BondSystem& bonds, const IceSheetSpec& spec) {
  spec.validate();
  if (spec.material >= system.materialCount())
    throw ParameterError("ice sheet material index " + std::to_string(spec.material) + " does not exist");
  IceSheetInfo info;
  const double d = sheetParticleDiameter(spec.thickness, spec.layers);
  const double r = 0.5 * d;
  const double rowPitch = d * std::sqrt(3.0) / 2.0;
  const double layerPitch = d * std::sqrt(2.0 / 3.0);
  info.diameter = d;
  info.layers = spec.layers;

  // lattice sites, z relative to the sheet bottom
  std::vector<Eigen::Vector3d> sites;
  const bool usePolygon = spec.polygon.size() >= 3;
  Eigen::Vector2d origin = spec.origin;
  int perRow = spec.perRow, rows = spec.rows;
  if (usePolygon) {
    Eigen::Vector2d lo = spec.polygon[0], hi = spec.polygon[0];
    for (const auto& p : spec.polygon) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    origin = lo - Eigen::Vector2d(d, d);
    perRow = int(std::ceil((hi.x() - origin.x()) / d)) + 2;
    rows = int(std::ceil((hi.y() - origin.y()) / rowPitch)) + 2;
  } else if (spec.cutToBox) {
    // enough sites to cover the box; the outline test below does the cut
    perRow = int(std::floor(spec.lengthX / d)) + 2;
    rows = int(std::floor(spec.widthY / rowPitch)) + 2;
  } else {
    if (perRow == 0) perRow = std::max(1, int(std::floor((spec.lengthX - 0.5 * d) / d + 1e-9)));
    if (rows == 0) rows = std::max(1, int(std::floor((spec.widthY - d) / rowPitch + 1e-9)) + 1);
  }
  const bool cut = spec.cutToBox && !usePolygon;
  const double slack = spec.touchTolerance * d;  // a sphere exactly touching a face is inside
  auto insideBox = [&](double x, double y) {
    return x - r >= origin.x() - slack && x + r <= origin.x() + spec.lengthX + slack && y - r >= origin.y() - slack &&
           y + r <= origin.y() + spec.widthY + slack;
  };
  // sites column by column from +x to -x, then row, then layer: particles near each other are near in
  // index (a bond reaches about one column, rows x layers, in index; laid out layer by layer it
  // reached a whole layer), so each thread's share of particles, contacts and bonds stays in its
  // cache; and the ice feed, which appends columns at -x, continues the order (docs/bonds.md, "Index order")
  std::vector<char> rowUsed(std::size_t(spec.layers) * std::size_t(rows), 0);
  for (int k = perRow - 1; k >= 0; --k)
    for (int row = 0; row < rows; ++row)
      for (int layer = 0; layer < spec.layers; ++layer) {
        const bool shifted = layer % 2 == 1;
        const double sx = shifted ? 0.5 * d : 0.0, sy = shifted ? d * std::sqrt(3.0) / 6.0 : 0.0;
        const double x = origin.x() + r + (k + (row % 2 ? 0.5 : 0.0)) * d + sx;
        const double y = origin.y() + r + row * rowPitch + sy;
        if (usePolygon && !insidePolygon(spec.polygon, x, y)) continue;
        if (cut && !insideBox(x, y)) continue;
        sites.emplace_back(x, y, r + layer * layerPitch);
        info.column.push_back(k);
        rowUsed[std::size_t(layer) * std::size_t(rows) + std::size_t(row)] = 1;
      }
  info.rowsPerLayer.assign(std::size_t(spec.layers), 0);
  for (int layer = 0; layer < spec.layers; ++layer)
    for (int row = 0; row < rows; ++row)
      info.rowsPerLayer[std::size_t(layer)] += rowUsed[std::size_t(layer) * std::size_t(rows) + std::size_t(row)];
  if (sites.empty()) throw ParameterError("ice sheet: the extent holds no particle of diameter " + std::to_string(d) + " m");
  info.rows = rows;
  info.perRow = perRow;

  // vertical placement
  const Material& mat = system.material(spec.material);
  const WaterConfig& water = system.config().water;
  double bottom = spec.bottomZ;
  if (spec.floating && water.enabled) {
    bottom = floatingBottom(sites, r, mat.density, water.density, water.level);
  }
  info.bottomZ = bottom;
  info.topZ = bottom + r + (spec.layers - 1) * layerPitch + r;
  info.freeboard = water.enabled ? info.topZ - water.level : 0.0;

  // particles
  system.store().reserve(system.store().size() + sites.size());
  info.firstParticle = system.store().size();
  info.lower = Eigen::Vector3d::Constant(1e300);
  info.upper = Eigen::Vector3d::Constant(-1e300);
  for (const auto& s : sites) {
    const Eigen::Vector3d c(s.x(), s.y(), bottom + s.z());
    const std::size_t p = system.addParticle(c, r, spec.material);
    info.mass += system.store().mass[p];
    info.lower = info.lower.cwiseMin(c - Eigen::Vector3d::Constant(r));
    info.upper = info.upper.cwiseMax(c + Eigen::Vector3d::Constant(r));
  }
  info.particleCount = sites.size();
  std::vector<Eigen::Vector3d>().swap(sites);  // not needed past here: off the set-up's peak

  // bonds between all touching neighbours: one pass counts them (to reserve the bonds and each
  // particle's exclusions exactly), one makes them; the positions do not move in between
  const TouchingPairs touching(system.store().position.data() + info.firstParticle, info.particleCount,
                               d * (1.0 + spec.touchTolerance), system.config().periodic);
  std::vector<std::uint32_t> partners(info.particleCount, 0);
  std::size_t pairCount = 0;
  touching.forEachPair([&](std::uint32_t a, std::uint32_t b) {
    ++partners[a];
    ++partners[b];
    ++pairCount;
  });
  info.bondType = bonds.addType(spec.bond);
  info.firstBond = bonds.bonds().size();
  bonds.bonds().reserve(info.firstBond + pairCount);
  PairExclusions& exclusions = system.exclusions();
  exclusions.resize(system.store().size());
  for (std::size_t a = 0; a < info.particleCount; ++a) exclusions.reserveMore(std::uint32_t(info.firstParticle + a), partners[a]);
  std::vector<std::uint32_t>().swap(partners);
  touching.forEachPair([&](std::uint32_t a, std::uint32_t b) {
    bonds.addBond(system, std::uint32_t(info.firstParticle + a), std::uint32_t(info.firstParticle + b), info.bondType);
  });
  info.bondCount = pairCount;
  return info;
}

}  // namespace icebond::ice
