#include "hydro/axisymmetric_radiation.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "hydro/quadrature.h"
#include "hydro/radiation_green_functions.h"
#include "common/validation.h"

namespace icebond::hydro {

namespace {

constexpr double kPi = 3.14159265358979323846;

using green::addAdaptive;
using green::addLogAdaptive;
using green::addSingular;
using green::addZeroFrequencyTail;
using green::Image;
using green::ImageSource;
using green::imageExactCount;
using green::imageSource;
using green::infiniteFrequencyImages;
using green::LogSums;
using green::propagatingWaveNumber;
using green::Segment;
using green::zeroFrequencyImages;

// Gauss points (parameter t in [0, 1], weight along the panel [m]) of a panel for factors that oscillate or
// decay with a wave number up to kEnd: pieces of at most 8 / kEnd, 10 points each
void panelRule(double length, double kEnd, std::vector<std::pair<double, double>>& pts) {
  const GaussLegendre& gl = gaussLegendre(10);
  const int pieces = std::max(1, int(std::ceil(kEnd * length / 8.0)));
  pts.clear();
  for (int p = 0; p < pieces; ++p)
    for (int g = 0; g < 10; ++g) {
      const double t = (p + 0.5 * (gl.nodes[g] + 1.0)) / pieces;
      pts.emplace_back(t, 0.5 * gl.weights[g] * length / pieces);
    }
}

constexpr double kLidRule = 10.0;  // the lid pairs' k rule ends at kLidRule / waterline-panel-size

constexpr int kWaveGauss = 4;    // Gauss points per panel for the wave part
constexpr int kKGauss = 10;      // Gauss points per interval of the k rule
constexpr double kDecay = 42.0;  // e^{-kDecay}: where a wave-part factor e^{k (z + zeta)} is dropped

// How the wave part's k rule is cut into chunks (shared by the body's tables and the lid's): two chunks
// (kind 1 and 2) over the sea-bed channel's nodes [0, bed) with every row, then chunks of kind 0 of at
// most a doubling of k (and at least one interval), each with the rows (panels, top first) whose factor
// e^{k z_top} at the chunk's first node is above e^{-kDecay}. Chunks without rows are dropped unless
// keepEmpty.
struct ChunkSpan {
  std::size_t c0, c1, rows;
  int kind;
};
std::vector<ChunkSpan> chunkSpans(const std::vector<double>& k, std::size_t q, std::size_t bed,
                                  const std::vector<double>& zTop, bool keepEmpty) {
  const std::size_t n = zTop.size();
  auto activeRows = [&](double kk) {
    std::size_t rows = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (kk * zTop[i] > -kDecay) rows = i + 1;
    return rows;
  };
  std::vector<ChunkSpan> spans;
  if (bed > 0)
    for (int kind : {1, 2}) spans.push_back({0, bed, n, kind});
  for (std::size_t c = bed; c < q;) {
    const double kStart = k[c];
    std::size_t c1 = c;
    while (c1 < q && (k[c1] <= 2.0 * kStart || c1 - c < std::size_t(kKGauss))) ++c1;
    const std::size_t rows = activeRows(kStart);
    if (rows > 0 || keepEmpty) spans.push_back({c, c1, rows, 0});
    c = c1;
  }
  return spans;
}
// A chunk (WaveChunk, LidChunk) laid out as `span`, its tables still empty.
template <class Chunk>
Chunk chunkOf(const ChunkSpan& span) {
  Chunk ch;
  ch.c0 = span.c0;
  ch.c1 = span.c1;
  ch.rows = span.rows;
  ch.kind = span.kind;
  return ch;
}

}  // namespace

AxisymmetricRadiationSolver::AxisymmetricRadiationSolver(std::vector<MeridianPoint> meridian,
                                                         const AxisymmetricRadiationOptions& options)
    : m_options(options) {
  m_options.validate();
  if (meridian.size() < 2)
    throw ParameterError("radiation meridian: needs at least 2 points, got " +
                         std::to_string(meridian.size()));
  for (std::size_t i = 0; i < meridian.size(); ++i) {
    const auto& p = meridian[i];
    if (!std::isfinite(p.r) || !std::isfinite(p.z) || p.r < 0.0 || p.z > 0.0)
      throw ParameterError("radiation meridian point " + std::to_string(i) + " (r = " + std::to_string(p.r) +
                           ", z = " + std::to_string(p.z) + ") m: needs r >= 0 and z <= 0");
    if (std::isfinite(options.waterDepth) && p.z <= -options.waterDepth)
      throw ParameterError("radiation meridian point " + std::to_string(i) + ": z = " + std::to_string(p.z) +
                           " m is at or below the sea bed (water-depth " +
                           std::to_string(options.waterDepth) + " m)");
    if (i > 0 && std::hypot(p.r - meridian[i - 1].r, p.z - meridian[i - 1].z) <= 0.0)
      throw ParameterError("radiation meridian: points " + std::to_string(i - 1) + " and " +
                           std::to_string(i) + " coincide");
  }
  if (meridian.front().z != 0.0 || !(meridian.front().r > 0.0))
    throw ParameterError(
        "radiation meridian: the first point must be on the waterline (z = 0, r > 0), got (r = " +
        std::to_string(meridian.front().r) + ", z = " + std::to_string(meridian.front().z) + ")");
  if (meridian.back().r != 0.0)
    throw ParameterError("radiation meridian: the last point must be on the axis (r = 0), got r = " +
                         std::to_string(meridian.back().r));
  m_waterlineRadius = meridian.front().r;
  for (const auto& p : meridian) m_draft = std::max(m_draft, -p.z);
  buildPanels(meridian);
  buildRankine();
  buildWaveTables();
  if (m_options.removeIrregularFrequencies) buildLid();
}

void AxisymmetricRadiationSolver::buildRankine() {
  const std::size_t n = m_panels.size();
  const bool finite = std::isfinite(m_options.waterDepth);
  for (int m = 0; m < 2; ++m) {
    for (Eigen::MatrixXd* x :
         {&m_sDirect[m], &m_dDirect[m], &m_sSurface[m], &m_dSurface[m], &m_sBed[m], &m_dBed[m]})
      x->setZero(n, n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double r = m_panels[i].rc, z = m_panels[i].zc;
    for (std::size_t j = 0; j < n; ++j) {
      const Panel& p = m_panels[j];
      const Segment s{p.r0, p.z0, p.r1, p.z1, p.nr, p.nz};
      for (Image img : {Image::Direct, Image::Surface, Image::Bed}) {
        if (img == Image::Bed && !finite) continue;
        double S[2] = {0, 0}, D[2] = {0, 0};
        if (img == Image::Direct && i == j) {
          addSingular(r, z, s, 0.5, S, D);
        } else {
          addAdaptive(r, z, s, imageSource(img, m_options.waterDepth), false, 0.0, 1.0, 0, S, D);
        }
        for (int m = 0; m < 2; ++m) {
          Eigen::MatrixXd& sm = img == Image::Direct    ? m_sDirect[m]
                                : img == Image::Surface ? m_sSurface[m]
                                                        : m_sBed[m];
          Eigen::MatrixXd& dm = img == Image::Direct    ? m_dDirect[m]
                                : img == Image::Surface ? m_dSurface[m]
                                                        : m_dBed[m];
          sm(i, j) = S[m];
          dm(i, j) = D[m];
        }
      }
    }
  }
  if (!finite) return;
  // the limits' image series beyond the bed image (the header of infiniteFrequencyImages)
  const double h = m_options.waterDepth;
  double rMax = 0.0;
  for (const Panel& p : m_panels) rMax = std::max({rMax, p.r0, p.r1});
  m_imageCount = imageExactCount(h, rMax);
  const std::vector<ImageSource> inf = infiniteFrequencyImages(h, m_imageCount);
  const std::vector<ImageSource> zero = zeroFrequencyImages(h, m_imageCount);
  for (int m = 0; m < 2; ++m) {
    m_sImagesInfinite[m].setZero(n, n);
    m_dImagesInfinite[m].setZero(n, n);
  }
  m_sImagesZero.setZero(n, n);
  m_dImagesZero.setZero(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = m_panels[i].rc, z = m_panels[i].zc;
    for (std::size_t j = 0; j < n; ++j) {
      const Panel& p = m_panels[j];
      const Segment s{p.r0, p.z0, p.r1, p.z1, p.nr, p.nz};
      double S[2] = {0, 0}, D[2] = {0, 0};
      for (const ImageSource& img : inf) addAdaptive(r, z, s, img, true, 0.0, 1.0, 0, S, D);
      for (int m = 0; m < 2; ++m) {
        m_sImagesInfinite[m](i, j) = S[m];
        m_dImagesInfinite[m](i, j) = D[m];
      }
      double S0[2] = {0, 0}, D0[2] = {0, 0};
      for (const ImageSource& img : zero) addAdaptive(r, z, s, img, true, 0.0, 1.0, 0, S0, D0);
      addZeroFrequencyTail(r, z, s, h, m_imageCount, S0[1], D0[1]);
      m_sImagesZero(i, j) = S0[1];
      m_dImagesZero(i, j) = D0[1];
    }
  }
}

void AxisymmetricRadiationSolver::fillFieldTables(std::size_t c0, std::size_t rows, bool withBed,
                                                  Eigen::MatrixXd (&field)[2]) const {
  const double h = m_options.waterDepth;
  for (std::size_t i = 0; i < rows; ++i) {
    const double r = m_panels[i].rc, z = m_panels[i].zc;
    for (Eigen::Index c = 0; c < field[0].cols(); ++c) {
      const double k = m_k[c0 + std::size_t(c)];
      double e = k * z > -2.0 * kDecay ? std::exp(k * z) : 0.0;
      if (withBed) e += std::exp(-k * (z + 2.0 * h));
      if (e == 0.0) continue;
      field[0](Eigen::Index(i), c) = e * ::j0(k * r);
      field[1](Eigen::Index(i), c) = e * ::j1(k * r);
    }
  }
}

void AxisymmetricRadiationSolver::buildWaveTables() {
  const std::size_t n = m_panels.size();
  const double h = m_options.waterDepth;
  const bool finite = std::isfinite(h);
  // source Gauss points
  const GaussLegendre& gl = gaussLegendre(kWaveGauss);
  m_sourcePoints.clear();
  double rMax = 0.0, zSrcTop = -std::numeric_limits<double>::infinity(), zColTop = zSrcTop;
  for (std::size_t j = 0; j < n; ++j) {
    const Panel& p = m_panels[j];
    for (int g = 0; g < kWaveGauss; ++g) {
      const double t = 0.5 * (gl.nodes[g] + 1.0);
      const double r = p.r0 + t * (p.r1 - p.r0), z = p.z0 + t * (p.z1 - p.z0);
      m_sourcePoints.push_back({r, z, 0.5 * gl.weights[g] * p.length * r, int(j)});
      rMax = std::max(rMax, r);
      zSrcTop = std::max(zSrcTop, z);
    }
    rMax = std::max(rMax, p.rc);
    zColTop = std::max(zColTop, p.zc);
  }
  const double dMin = -(zSrcTop + zColTop);
  m_kMax = kDecay / dMin;
  // k rule: intervals of one period of cos(k (r + rho)) at most; graded from k = 0 on the scale 1/h in finite
  // depth
  const double lOsc = kPi / rMax;
  double l0 = lOsc;
  if (finite) l0 = std::min(lOsc, 0.1 / h);
  std::vector<double> edges{0.0};
  double len = l0;
  while (edges.back() < m_kMax) {
    edges.push_back(edges.back() + len);
    len = std::min(lOsc, len * 1.5);
  }
  m_kMax = edges.back();
  m_kEdges = edges;
  const GaussLegendre& kg = gaussLegendre(kKGauss);
  m_k.clear();
  m_kWeight.clear();
  for (std::size_t e = 0; e + 1 < edges.size(); ++e)
    for (int g = 0; g < kKGauss; ++g) {
      m_k.push_back(edges[e] + 0.5 * (edges[e + 1] - edges[e]) * (kg.nodes[g] + 1.0));
      m_kWeight.push_back(0.5 * (edges[e + 1] - edges[e]) * kg.weights[g]);
    }
  const std::size_t q = m_k.size();
  // sea-bed channels needed while e^{-k (2h - 2 draft)} is not negligible
  m_kBedNodes = 0;
  if (finite) {
    const double gap = 2.0 * (h - m_draft);
    while (m_kBedNodes < q && m_k[m_kBedNodes] * gap < kDecay) ++m_kBedNodes;
  }
  // deepest level a node still sees: panel i is active for node k when its top is above -kDecay / k
  std::vector<double> zTop(n);
  for (std::size_t i = 0; i < n; ++i) zTop[i] = std::max(m_panels[i].z0, m_panels[i].z1);
  m_chunks.clear();
  for (const ChunkSpan& span : chunkSpans(m_k, q, m_kBedNodes, zTop, false))
    m_chunks.push_back(chunkOf<WaveChunk>(span));
  m_tableEntries = 0;
  for (WaveChunk& ch : m_chunks) {
    const std::size_t nq = ch.c1 - ch.c0, rows = ch.rows;
    const bool withBed = ch.kind == 2;
    for (int m = 0; m < 2; ++m) {
      ch.field[m].setZero(rows, nq);
      ch.srcS[m].setZero(rows, nq);
      ch.srcD[m].setZero(rows, nq);
    }
    m_tableEntries += 6 * rows * nq;
    fillFieldTables(ch.c0, rows, withBed, ch.field);
    for (const SourcePoint& sp : m_sourcePoints) {
      if (std::size_t(sp.panel) >= rows) continue;
      const Panel& p = m_panels[sp.panel];
      for (std::size_t c = 0; c < nq; ++c) {
        const double k = m_k[ch.c0 + c];
        const double x = k * sp.r;
        const double e = k * sp.z > -2.0 * kDecay ? std::exp(k * sp.z) : 0.0;
        const double eb = withBed ? std::exp(-k * (sp.z + 2.0 * h)) : 0.0;
        if (e == 0.0 && eb == 0.0) continue;
        const double j0 = ::j0(x), j1 = ::j1(x);
        const double djm[2] = {-k * j1, x > 0 ? k * (j0 - j1 / x) : 0.5 * k};  // d/drho of J_m(k rho)
        const double jm[2] = {j0, j1};
        for (int m = 0; m < 2; ++m) {
          ch.srcS[m](sp.panel, c) += sp.w * (e + eb) * jm[m];
          ch.srcD[m](sp.panel, c) += sp.w * (p.nr * djm[m] * (e + eb) + p.nz * jm[m] * k * (e - eb));
        }
      }
    }
  }
}

void AxisymmetricRadiationSolver::buildLid() {
  const std::size_t n = m_panels.size(), nl = m_lid.size();
  const double h = m_options.waterDepth;
  const bool finite = std::isfinite(h);
  // b: where the subtracted kernel q(k) turns on (k ~ 1/b). Small, the waterline panel: at k << 1/b the remainder
  // F - 1 - q keeps the size of F - 1 (q2 -> 2 nu^2 b^2); with b = r_wl it was 2 nu^2 r_wl^2 there, which the k rule
  // of deep water (no grading near k = 0) could not cancel against the closed form for deep panels (the Arctic
  // Spar in deep water: B55 off by a factor 2 at 3 rad/s)
  m_lidScale = m_options.waterlinePanelSize > 0.0 ? m_options.waterlinePanelSize : 0.25 * m_options.panelSize;
  const double b = m_lidScale;
  auto segment = [](const Panel& p) { return Segment{p.r0, p.z0, p.r1, p.z1, p.nr, p.nz}; };
  // Rankine parts (direct, free-surface and sea-bed images; on the lid the first two coincide) and the ring
  // integrals of the closed-form kernels
  for (int m = 0; m < 2; ++m) {
    LidTables& t = m_lidTables[m];
    for (Eigen::MatrixXd* x : {&t.rankSBL, &t.q1SBL, &t.q2SBL}) x->setZero(n, nl);
    for (Eigen::MatrixXd* x : {&t.rankSLB, &t.rankDLB, &t.q1SLB, &t.q2SLB, &t.q1DLB, &t.q2DLB})
      x->setZero(nl, n);
    for (Eigen::MatrixXd* x : {&t.rankSLL, &t.q1SLL, &t.q2SLL}) x->setZero(nl, nl);
  }
  auto rankine = [&](double r, double z, const Panel& p, bool self, double S[2], double D[2]) {
    const Segment sg = segment(p);
    for (Image img : {Image::Direct, Image::Surface, Image::Bed}) {
      if (img == Image::Bed && !finite) continue;
      if (self && img != Image::Bed) {
        addSingular(r, z, sg, 0.5, S, D);
      } else {
        addAdaptive(r, z, sg, imageSource(img, h), false, 0.0, 1.0, 0, S, D);
      }
    }
  };
  for (std::size_t i = 0; i < n; ++i) {  // field on the body, source on the lid
    const double r = m_panels[i].rc, z = m_panels[i].zc;
    for (std::size_t j = 0; j < nl; ++j) {
      double S[2] = {0, 0}, D[2] = {0, 0};
      rankine(r, z, m_lid[j], false, S, D);
      LogSums q;
      addLogAdaptive(r, z, segment(m_lid[j]), b, 0.0, 1.0, 0, false, q);
      for (int m = 0; m < 2; ++m) {
        m_lidTables[m].rankSBL(i, j) = S[m];
        m_lidTables[m].q1SBL(i, j) = q.s1[m];
        m_lidTables[m].q2SBL(i, j) = q.s2[m];
      }
    }
  }
  for (std::size_t i = 0; i < nl; ++i) {  // field on the lid
    const double r = m_lid[i].rc;
    for (std::size_t j = 0; j < n; ++j) {
      double S[2] = {0, 0}, D[2] = {0, 0};
      rankine(r, 0.0, m_panels[j], false, S, D);
      LogSums q;
      addLogAdaptive(r, 0.0, segment(m_panels[j]), b, 0.0, 1.0, 0, true, q);
      for (int m = 0; m < 2; ++m) {
        LidTables& t = m_lidTables[m];
        t.rankSLB(i, j) = S[m];
        t.rankDLB(i, j) = D[m];
        t.q1SLB(i, j) = q.s1[m];
        t.q2SLB(i, j) = q.s2[m];
        t.q1DLB(i, j) = q.d1[m];
        t.q2DLB(i, j) = q.d2[m];
      }
    }
    for (std::size_t j = 0; j < nl; ++j) {
      double S[2] = {0, 0}, D[2] = {0, 0};
      rankine(r, 0.0, m_lid[j], i == j, S, D);
      LogSums q;
      if (i == j) {  // split at the collocation point: the kernels' ring integrals have a kink there
        addLogAdaptive(r, 0.0, segment(m_lid[j]), b, 0.0, 0.5, 0, false, q);
        addLogAdaptive(r, 0.0, segment(m_lid[j]), b, 0.5, 1.0, 0, false, q);
      } else {
        addLogAdaptive(r, 0.0, segment(m_lid[j]), b, 0.0, 1.0, 0, false, q);
      }
      for (int m = 0; m < 2; ++m) {
        m_lidTables[m].rankSLL(i, j) = S[m];
        m_lidTables[m].q1SLL(i, j) = q.s1[m];
        m_lidTables[m].q2SLL(i, j) = q.s2[m];
      }
    }
  }

  // the k rule of the lid pairs: the body's nodes up to the first interval end at or above kLidRule / the
  // waterline panel size (the remainder, F - 1 - q, decays as nu^3 / k^3)
  const double small =
      m_options.waterlinePanelSize > 0.0 ? m_options.waterlinePanelSize : 0.25 * m_options.panelSize;
  const std::size_t intervals = m_kEdges.size() - 1;
  std::size_t e1 = 1;
  while (e1 < intervals && m_kEdges[e1] < kLidRule / small) ++e1;
  m_kLidNodes = e1 * kKGauss;
  m_kLid = m_kEdges[e1];
  std::vector<double> zTop(n);
  for (std::size_t i = 0; i < n; ++i) zTop[i] = std::max(m_panels[i].z0, m_panels[i].z1);
  const std::size_t q = m_kLidNodes, bed = std::min(m_kBedNodes, q);
  m_lidChunks.clear();
  // chunks without body rows are kept: the lid-lid pairs
  for (const ChunkSpan& span : chunkSpans(m_k, q, bed, zTop, true)) m_lidChunks.push_back(chunkOf<LidChunk>(span));
  std::vector<std::pair<double, double>> pts;
  for (LidChunk& ch : m_lidChunks) {
    const std::size_t nq = ch.c1 - ch.c0, rows = ch.rows;
    const bool withBed = ch.kind == 2;
    const double kEnd = m_k[ch.c1 - 1];
    for (int m = 0; m < 2; ++m) {
      ch.bodyField[m].setZero(rows, nq);
      ch.bodySrcS[m].setZero(rows, nq);
      ch.bodySrcD[m].setZero(rows, nq);
      ch.lidField[m].setZero(nl, nq);
      ch.lidSrcS[m].setZero(nl, nq);
    }
    m_tableEntries += 6 * rows * nq + 4 * nl * nq;
    fillFieldTables(ch.c0, rows, withBed, ch.bodyField);
    for (std::size_t i = 0; i < rows; ++i) {
      // source factors of the body panel on a rule fine enough for this chunk's k
      const Panel& p = m_panels[i];
      panelRule(p.length, kEnd, pts);
      for (const auto& [t, wl] : pts) {
        const double sr = p.r0 + t * (p.r1 - p.r0), sz = p.z0 + t * (p.z1 - p.z0), w = wl * sr;
        for (std::size_t c = 0; c < nq; ++c) {
          const double k = m_k[ch.c0 + c], x = k * sr;
          const double ee = k * sz > -2.0 * kDecay ? std::exp(k * sz) : 0.0;
          const double eb = withBed ? std::exp(-k * (sz + 2.0 * h)) : 0.0;
          if (ee == 0.0 && eb == 0.0) continue;
          const double j0 = ::j0(x), j1 = ::j1(x);
          const double djm[2] = {-k * j1, x > 0 ? k * (j0 - j1 / x) : 0.5 * k};
          const double jm[2] = {j0, j1};
          for (int m = 0; m < 2; ++m) {
            ch.bodySrcS[m](i, c) += w * (ee + eb) * jm[m];
            ch.bodySrcD[m](i, c) += w * (p.nr * djm[m] * (ee + eb) + p.nz * jm[m] * k * (ee - eb));
          }
        }
      }
    }
    for (std::size_t i = 0; i < nl; ++i) {
      const Panel& p = m_lid[i];
      for (std::size_t c = 0; c < nq; ++c) {
        const double k = m_k[ch.c0 + c];
        const double u = 1.0 + (withBed ? std::exp(-2.0 * k * h) : 0.0);
        ch.lidField[0](i, c) = u * ::j0(k * p.rc);
        ch.lidField[1](i, c) = u * ::j1(k * p.rc);
      }
      panelRule(p.length, kEnd, pts);
      for (const auto& [t, wl] : pts) {
        const double sr = p.r0 + t * (p.r1 - p.r0), w = wl * sr;
        for (std::size_t c = 0; c < nq; ++c) {
          const double k = m_k[ch.c0 + c];
          const double u = 1.0 + (withBed ? std::exp(-2.0 * k * h) : 0.0);
          ch.lidSrcS[0](i, c) += w * u * ::j0(k * sr);
          ch.lidSrcS[1](i, c) += w * u * ::j1(k * sr);
        }
      }
    }
  }
  // Gauss points of the lid panels for the pole terms
  m_lidSourcePoints.clear();
  for (std::size_t j = 0; j < nl; ++j) {
    const Panel& p = m_lid[j];
    panelRule(p.length, m_kLid, pts);
    for (const auto& [t, wl] : pts) {
      const double sr = p.r0 + t * (p.r1 - p.r0);
      m_lidSourcePoints.push_back({sr, 0.0, wl * sr, int(j)});
    }
  }
}

double AxisymmetricRadiationSolver::irregularFrequencyEstimate() const {
  // the interior of a vertical cylinder of the waterline radius a and the draft T, phi = 0 on its wall and
  // bottom, phi_z = nu phi on its lid z = 0: phi = J_m(k r) sinh(k (z + T)) cos(m t) with J_m(k a) = 0, so
  // nu = k coth(k T); the lowest is m = 0, k a = j_{0,1} = 2.404826 (m = 1: j_{1,1} = 3.831706). Exact for a
  // truncated cylinder, an estimate for other hulls (John 1950).
  const double a = m_waterlineRadius, T = m_draft;
  const double kr = 2.404825557695773 / a;
  return std::sqrt(m_options.gravity * kr / std::tanh(kr * T));
}

void AxisymmetricRadiationSolver::solveMode(int mode, const Eigen::MatrixXcd& s, const Eigen::MatrixXcd& d,
                                            const LidSystem* lid, Eigen::Matrix2cd& forces,
                                            double& lidRatio) const {
  const std::size_t n = m_panels.size(), nl = lid ? m_lid.size() : 0, nt = n + nl;
  // body rows: 2 pi phi - D phi (+ nu S_bL phi'); lid rows: 4 pi phi' - D_Lb phi + nu S_LL phi'
  Eigen::MatrixXcd a(nt, nt);
  a.topLeftCorner(n, n) = -d;
  a.diagonal().head(n).array() += 2.0 * kPi;
  if (lid) {
    a.topRightCorner(n, nl) = lid->nu * lid->sBL;
    a.bottomLeftCorner(nl, n) = -lid->dLB;
    a.bottomRightCorner(nl, nl) = lid->nu * lid->sLL;
    a.diagonal().tail(nl).array() += 4.0 * kPi;
  }
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
  const double c = mode == 0 ? 2.0 * kPi : kPi;  // int_0^2pi cos^2(m t) dt
  const int cols = mode == 0 ? 1 : 2;
  Eigen::MatrixXcd rhs(nt, cols);
  const Eigen::VectorXcd nj[2] = {(mode == 0 ? m_nHeave : m_nSurge).cast<std::complex<double>>(),
                                  m_nPitch.cast<std::complex<double>>()};
  for (int j = 0; j < cols; ++j) {
    rhs.col(j).head(n) = -(s * nj[j]);
    if (lid) rhs.col(j).tail(nl) = -(lid->sLB * nj[j]);
  }
  const Eigen::MatrixXcd phi = lu.solve(rhs);
  if (lid)
    for (int j = 0; j < cols; ++j)
      lidRatio = std::max(
          lidRatio, phi.col(j).tail(nl).cwiseAbs().maxCoeff() / phi.col(j).head(n).cwiseAbs().maxCoeff());
  if (mode == 0) {
    forces(0, 0) =
        c *
        phi.col(0).head(n).cwiseProduct(m_nHeave.cwiseProduct(m_weight).cast<std::complex<double>>()).sum();
    forces(0, 1) = forces(1, 0) = forces(1, 1) = 0.0;
    return;
  }
  // forces(i, j): generalized force i (0 surge, 1 pitch) of the motion j
  const Eigen::VectorXcd ws = m_nSurge.cwiseProduct(m_weight).cast<std::complex<double>>();
  const Eigen::VectorXcd wp = m_nPitch.cwiseProduct(m_weight).cast<std::complex<double>>();
  for (int j = 0; j < 2; ++j) {
    forces(0, j) = c * phi.col(j).head(n).cwiseProduct(ws).sum();
    forces(1, j) = c * phi.col(j).head(n).cwiseProduct(wp).sum();
  }
}

RadiationCoefficients AxisymmetricRadiationSolver::solve(const std::vector<double>& frequencies) const {
  for (std::size_t i = 0; i < frequencies.size(); ++i)
    requireRange("frequency[" + std::to_string(i) + "]", frequencies[i], 0.0, false, 1e3, true);
  RadiationCoefficients out;
  out.frequencies = frequencies;
  std::sort(out.frequencies.begin(), out.frequencies.end());
  const std::size_t n = m_panels.size(), q = m_k.size();
  const double rho = m_options.waterDensity, h = m_options.waterDepth;
  const bool finite = std::isfinite(h);

  auto toMatrix = [&](const Eigen::Matrix2cd f[2], double omega, bool damping) {
    Matrix6d a = Matrix6d::Zero();
    auto val = [&](std::complex<double> x) { return damping ? -rho * omega * x.imag() : -rho * x.real(); };
    const double a11 = val(f[1](0, 0)), a15 = val(f[1](0, 1)), a51 = val(f[1](1, 0)), a55 = val(f[1](1, 1));
    a(0, 0) = a(1, 1) = a11;
    a(2, 2) = val(f[0](0, 0));
    a(3, 3) = a(4, 4) = a55;
    a(0, 4) = a15;
    a(4, 0) = a51;
    a(1, 3) = -a15;
    a(3, 1) = -a51;
    return a;
  };

  // limits: Rankine images only (in finite depth the sea bed's series; heave at omega = 0 diverges there, and its
  // entry keeps the deep-water rigid-lid value)
  out.heaveAddedMassZeroDiverges = finite;
  for (int lim = 0; lim < 2; ++lim) {
    const double sign = lim == 0 ? 1.0 : -1.0;  // omega = 0: rigid lid (+), omega = inf: phi = 0 (-)
    Eigen::Matrix2cd f[2];
    for (int m = 0; m < 2; ++m) {
      Eigen::MatrixXcd s = (m_sDirect[m] + sign * m_sSurface[m]).cast<std::complex<double>>();
      Eigen::MatrixXcd d = (m_dDirect[m] + sign * m_dSurface[m]).cast<std::complex<double>>();
      if (finite && (lim == 1 || m == 1)) {
        const Eigen::MatrixXd& si = lim == 1 ? m_sImagesInfinite[m] : m_sImagesZero;
        const Eigen::MatrixXd& di = lim == 1 ? m_dImagesInfinite[m] : m_dImagesZero;
        s = (m_sDirect[m] + sign * m_sSurface[m] + m_sBed[m] + si).cast<std::complex<double>>();
        d = (m_dDirect[m] + sign * m_dSurface[m] + m_dBed[m] + di).cast<std::complex<double>>();
      }
      double unused = 0.0;
      solveMode(m, s, d, nullptr, f[m], unused);  // the limits have no irregular frequencies: no lid
    }
    (lim == 0 ? out.addedMassZero : out.addedMassInfinite) = toMatrix(f, 0.0, false);
  }

  std::size_t widest = 0;
  for (const WaveChunk& ch : m_chunks) widest = std::max(widest, ch.c1 - ch.c0);
  for (const LidChunk& ch : m_lidChunks) widest = std::max(widest, ch.c1 - ch.c0);
  Eigen::MatrixXd sw(n, n), dw(n, n), scaled(n, widest);
  Eigen::VectorXd weightKind[3] = {Eigen::VectorXd(q), Eigen::VectorXd(q), Eigen::VectorXd(q)};
  Eigen::MatrixXcd s(n, n), d(n, n);
  Eigen::VectorXd a0(n), bS(n), bD(n);
  // the lid's blocks (removeIrregularFrequencies)
  const bool withLid = !m_lid.empty();
  const std::size_t nl = m_lid.size(), ql = m_kLidNodes;
  Eigen::VectorXd lidWeight[3] = {Eigen::VectorXd(ql), Eigen::VectorXd(ql), Eigen::VectorXd(ql)};
  Eigen::MatrixXd tSBL(n, nl), tSLB(nl, n), tDLB(nl, n), tSLL(nl, nl), lidScaled(nl, widest),
      bodyScaled(n, widest);
  Eigen::VectorXd a0L(nl), bSL(nl);
  LidSystem lid;
  for (double omega : out.frequencies) {
    const double nu = omega * omega / m_options.gravity;
    const double k0 = propagatingWaveNumber(nu, h);
    if (!(k0 < m_kMax))
      throw ParameterError("frequency " + std::to_string(omega) + " rad/s: wave number " +
                           std::to_string(k0) + " 1/m is beyond the panel resolution (k max " +
                           std::to_string(m_kMax) + " 1/m); use smaller panels or a lower frequency");
    // F(k) = (k + nu) / D(k), residue at k0
    auto dFun = [&](double k) {
      if (!finite) return k - nu;
      const double x = std::exp(-2.0 * k * h);
      return k * (1.0 - x) - nu * (1.0 + x);
    };
    double dPrime = 1.0;
    if (finite) {
      const double x = std::exp(-2.0 * k0 * h);
      dPrime = (1.0 - x) + 2.0 * k0 * h * x + 2.0 * nu * h * x;
    }
    const double res = (k0 + nu) / dPrime;
    double poleSum = 0.0;
    for (std::size_t c = 0; c < q; ++c) {
      const double k = m_k[c], w = m_kWeight[c];
      poleSum += w / (k - k0);
      const double F = (k + nu) / dFun(k);
      weightKind[0](c) = w * (F - 1.0);
      weightKind[1](c) = -w;
      weightKind[2](c) = w * F;
    }
    const double gammaRe = res * (std::log((m_kMax - k0) / k0) - poleSum);
    const std::complex<double> pole(gammaRe, kPi * res);
    // lid pairs: F u u - e e less q e e (q = 2 nu (1 - e^{-kb}) / k + 2 nu^2 (1 - e^{-kb})^2 / k^2, in closed
    // form below), on the nodes up to m_kLid
    std::complex<double> poleLid;
    if (withLid) {
      if (!(k0 < m_kLid))
        throw ParameterError("frequency " + std::to_string(omega) + " rad/s: wave number " +
                             std::to_string(k0) + " 1/m is beyond the lid's k rule (" +
                             std::to_string(m_kLid) +
                             " 1/m); use smaller waterline panels or a lower frequency");
      double poleSumLid = 0.0;
      for (std::size_t c = 0; c < ql; ++c) {
        const double k = m_k[c], w = m_kWeight[c], x = -std::expm1(-k * m_lidScale) / k;
        const double qk = 2.0 * nu * x + 2.0 * nu * nu * x * x;
        poleSumLid += w / (k - k0);
        lidWeight[0](c) = weightKind[0](c) - w * qk;
        lidWeight[1](c) = weightKind[1](c) - w * qk;
        lidWeight[2](c) = weightKind[2](c);
      }
      poleLid = {res * (std::log((m_kLid - k0) / k0) - poleSumLid), kPi * res};
      lid.nu = nu;
    }
    Eigen::Matrix2cd f[2];
    for (int m = 0; m < 2; ++m) {
      // principal-value part on the k rule, chunk by chunk on the panels each chunk reaches
      sw.setZero();
      dw.setZero();
      for (const WaveChunk& ch : m_chunks) {
        const std::size_t nq = ch.c1 - ch.c0, rows = ch.rows;
        scaled.topLeftCorner(rows, nq).noalias() =
            ch.field[m] * weightKind[ch.kind].segment(ch.c0, nq).asDiagonal();
        sw.topLeftCorner(rows, rows).noalias() += scaled.topLeftCorner(rows, nq) * ch.srcS[m].transpose();
        dw.topLeftCorner(rows, rows).noalias() += scaled.topLeftCorner(rows, nq) * ch.srcD[m].transpose();
      }
      // pole: field and source factors at k0
      for (std::size_t i = 0; i < n; ++i) {
        const double e =
            std::exp(k0 * m_panels[i].zc) + (finite ? std::exp(-k0 * (m_panels[i].zc + 2.0 * h)) : 0.0);
        a0(i) = e * (m == 0 ? ::j0(k0 * m_panels[i].rc) : ::j1(k0 * m_panels[i].rc));
      }
      bS.setZero();
      bD.setZero();
      for (const SourcePoint& sp : m_sourcePoints) {
        const Panel& p = m_panels[sp.panel];
        const double x = k0 * sp.r, j0 = ::j0(x), j1 = ::j1(x);
        const double e = std::exp(k0 * sp.z), eb = finite ? std::exp(-k0 * (sp.z + 2.0 * h)) : 0.0;
        const double jm = m == 0 ? j0 : j1, djm = m == 0 ? -k0 * j1 : k0 * (j0 - j1 / x);
        bS(sp.panel) += sp.w * (e + eb) * jm;
        bD(sp.panel) += sp.w * (p.nr * djm * (e + eb) + p.nz * jm * k0 * (e - eb));
      }
      sw = m_sDirect[m] + m_sSurface[m] + 2.0 * kPi * sw;
      dw = m_dDirect[m] + m_dSurface[m] + 2.0 * kPi * dw;
      if (finite) {
        sw += m_sBed[m];
        dw += m_dBed[m];
      }
      s = sw.cast<std::complex<double>>();
      d = dw.cast<std::complex<double>>();
      s.noalias() += (2.0 * kPi * pole) * (a0 * bS.transpose()).cast<std::complex<double>>();
      d.noalias() += (2.0 * kPi * pole) * (a0 * bD.transpose()).cast<std::complex<double>>();
      if (withLid) {
        tSBL.setZero();
        tSLB.setZero();
        tDLB.setZero();
        tSLL.setZero();
        for (const LidChunk& ch : m_lidChunks) {
          const std::size_t nq = ch.c1 - ch.c0, rows = ch.rows;
          const auto wk = lidWeight[ch.kind].segment(ch.c0, nq).asDiagonal();
          lidScaled.leftCols(nq).noalias() = ch.lidField[m] * wk;
          tSLL.noalias() += lidScaled.leftCols(nq) * ch.lidSrcS[m].transpose();
          if (rows == 0) continue;
          tSLB.leftCols(rows).noalias() += lidScaled.leftCols(nq) * ch.bodySrcS[m].transpose();
          tDLB.leftCols(rows).noalias() += lidScaled.leftCols(nq) * ch.bodySrcD[m].transpose();
          bodyScaled.topLeftCorner(rows, nq).noalias() = ch.bodyField[m] * wk;
          tSBL.topRows(rows).noalias() += bodyScaled.topLeftCorner(rows, nq) * ch.lidSrcS[m].transpose();
        }
        const double u0 = 1.0 + (finite ? std::exp(-2.0 * k0 * h) : 0.0);
        for (std::size_t i = 0; i < nl; ++i)
          a0L(i) = u0 * (m == 0 ? ::j0(k0 * m_lid[i].rc) : ::j1(k0 * m_lid[i].rc));
        bSL.setZero();
        for (const SourcePoint& sp : m_lidSourcePoints)
          bSL(sp.panel) += sp.w * u0 * (m == 0 ? ::j0(k0 * sp.r) : ::j1(k0 * sp.r));
        const LidTables& t = m_lidTables[m];
        const double c1 = 2.0 * nu, c2 = 2.0 * nu * nu;
        const std::complex<double> p = 2.0 * kPi * poleLid;
        lid.sBL = (t.rankSBL + 2.0 * kPi * tSBL + c1 * t.q1SBL + c2 * t.q2SBL).cast<std::complex<double>>();
        lid.sBL.noalias() += p * (a0 * bSL.transpose()).cast<std::complex<double>>();
        lid.sLB = (t.rankSLB + 2.0 * kPi * tSLB + c1 * t.q1SLB + c2 * t.q2SLB).cast<std::complex<double>>();
        lid.sLB.noalias() += p * (a0L * bS.transpose()).cast<std::complex<double>>();
        lid.dLB = (t.rankDLB + 2.0 * kPi * tDLB + c1 * t.q1DLB + c2 * t.q2DLB).cast<std::complex<double>>();
        lid.dLB.noalias() += p * (a0L * bD.transpose()).cast<std::complex<double>>();
        lid.sLL = (t.rankSLL + 2.0 * kPi * tSLL + c1 * t.q1SLL + c2 * t.q2SLL).cast<std::complex<double>>();
        lid.sLL.noalias() += p * (a0L * bSL.transpose()).cast<std::complex<double>>();
      }
      solveMode(m, s, d, withLid ? &lid : nullptr, f[m], out.lidPotentialRatio);
    }
    out.addedMass.push_back(toMatrix(f, omega, false));
    out.damping.push_back(toMatrix(f, omega, true));
    const Matrix6d& A = out.addedMass.back();
    const Matrix6d& B = out.damping.back();
    if (A(0, 4) != 0.0)
      out.reciprocityErrorAddedMass =
          std::max(out.reciprocityErrorAddedMass, std::abs(A(0, 4) - A(4, 0)) / std::abs(A(0, 4)));
    if (B(0, 4) != 0.0)
      out.reciprocityErrorDamping =
          std::max(out.reciprocityErrorDamping, std::abs(B(0, 4) - B(4, 0)) / std::abs(B(0, 4)));
  }
  return out;
}

}  // namespace icebond::hydro
