#include "runtime/scene_snapshots.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

#include <algorithm>
#include <cstdio>

#include "bullet_ext/bullet_eigen.h"
#include "bullet_ext/shape_surface.h"
#include "ice/bond_system.h"
#include "ice/particle_store.h"
#include "common/validation.h"
#include "mooring/mooring_system.h"
#include "runtime/vtk_xml.h"

namespace icebond::scenes {

namespace fs = std::filesystem;

SceneSnapshotWriter::SceneSnapshotWriter(fs::path outDir, SnapshotOptions options)
    : m_dir(std::move(outDir)), m_options(options) {
  requireRange("vtk-stride", options.stride, 1, true, 1e9, true);
  fs::create_directories(m_dir / "vtk");
}

void SceneSnapshotWriter::restore(const std::vector<double>& times) { m_times = times; }

namespace {

std::string numbered(const char* stem, std::size_t k, const char* extension) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s_%06zu.%s", stem, k, extension);
  return name;
}

void writeIndex(const fs::path& file, const std::vector<double>& times, const char* stem, const char* extension) {
  std::vector<std::string> files;
  for (std::size_t k = 0; k < times.size(); ++k) files.push_back("vtk/" + numbered(stem, k, extension));
  vtk::writeCollection(file, times, files);
}

}  // namespace

void SceneSnapshotWriter::write(double time, const SnapshotSources& src) {
  const std::size_t k = m_times.size();
  const double previous = k > 0 ? m_times.back() : -1e300;
  std::vector<std::pair<std::string, std::string>> blocks;
  auto block = [&](const char* name, const char* extension) {
    blocks.emplace_back(name, numbered(name, k, extension));
    return m_dir / "vtk" / blocks.back().second;
  };
  const int stride = m_options.stride;

  if (src.particles) {
    const ice::ParticleStore& p = *src.particles;
    const std::size_t n = p.size();
    m_written.assign(n, -1);
    std::vector<Eigen::Vector3d> x, v, w;
    std::vector<double> r, intact, piece;
    std::vector<std::int64_t> id;
    if (src.bonds) {
      src.bonds->intactBondsPerParticle(n, m_intact);
      src.bonds->pieceIds(p.id, m_piece);
    }
    for (std::size_t i = 0; i < n; i += std::size_t(stride)) {
      m_written[i] = std::int32_t(x.size());
      x.push_back(p.position[i]);
      v.push_back(p.velocity[i]);
      w.push_back(p.angularVelocity[i]);
      r.push_back(p.radius[i]);
      id.push_back(std::int64_t(p.id[i]));
      if (src.bonds) intact.push_back(m_intact[i]), piece.push_back(m_piece[i]);
    }
    std::vector<vtk::Field> fields = {vtk::floatField("radius_m", r), vtk::vectorField("velocity_m_per_s", v),
                                      vtk::vectorField("angular_velocity_rad_per_s", w),
                                      vtk::int64Field("particle_id", id)};
    if (src.bonds) {
      fields.push_back(vtk::floatField("intact_bonds", intact));
      std::vector<std::int64_t> pieces(piece.begin(), piece.end());
      fields.push_back(vtk::int64Field("piece_id", std::move(pieces)));
    }
    vtk::writePointCloudVtu(block("particles", "vtu"), x, fields);

    if (src.bonds && m_options.bondLines) {
      const ice::BondStore& b = src.bonds->bonds();
      vtk::PolyData d;
      d.points = x;
      std::vector<double> sigma, tau;
      for (std::size_t e = 0; e < b.size(); ++e) {
        if (b.status[e] != ice::BondStatus::Intact) continue;
        const std::int32_t a = m_written[b.first[e]], c = m_written[b.second[e]];
        if (a < 0 || c < 0) continue;
        d.lines.add({a, c});
        const ice::BondType& type = b.types[b.type[e]];
        const ice::BondAssessment stress = src.bonds->assessment(e);
        sigma.push_back(stress.sigma / type.tensileStrength);
        tau.push_back(stress.tau / type.shearStrength);
      }
      d.cellData = {vtk::floatField("sigma_over_sigma_c", sigma), vtk::floatField("tau_over_tau_c", tau)};
      vtk::writePolyDataVtp(block("bonds", "vtp"), d);
    }
  }

  if (src.bonds) {
    // bonds broken in (previous snapshot, now]: the events are in time order
    const auto& ev = src.bonds->events();
    auto first = std::upper_bound(ev.begin(), ev.end(), previous,
                                  [](double t, const ice::BondBreakEvent& e) { return t < e.time; });
    vtk::PolyData d;
    std::vector<std::int32_t> mode;
    std::vector<double> when, sigma, tau;
    for (auto e = first; e != ev.end() && e->time <= time; ++e) {
      d.verts.add({std::int32_t(d.points.size())});
      d.points.push_back(e->position);
      mode.push_back(std::int32_t(e->mode));
      when.push_back(e->time);
      sigma.push_back(e->sigma);
      tau.push_back(e->tau);
    }
    // mode: 0 scripted, 1 tension, 2 shear (ice/bond_failure.h)
    d.pointData = {vtk::int32Field("mode", mode), vtk::floatField("time_s", when), vtk::floatField("sigma_Pa", sigma),
                   vtk::floatField("tau_Pa", tau)};
    vtk::writePolyDataVtp(block("breaks", "vtp"), d);
  }

  if (src.hull) {
    if (!m_hullSurfaceMade) {
      m_hullSurface = btx::shapeSurface(*src.hull->getCollisionShape(), m_options.circleSegments);
      m_hullSurfaceMade = true;
    }
    const Eigen::Isometry3d pose = btx::toEigen(src.hull->getWorldTransform());
    vtk::PolyData d;
    d.points.reserve(m_hullSurface.vertices.size());
    for (const auto& v : m_hullSurface.vertices) d.points.push_back(pose * v);
    for (const auto& t : m_hullSurface.triangles) d.polys.add({t[0], t[1], t[2]});
    vtk::writePolyDataVtp(block("hull", "vtp"), d);
  }

  if (src.mooring) {
    vtk::PolyData d;
    std::vector<double> tension;
    std::vector<std::int32_t> lineIndex;
    std::vector<Eigen::Vector3d> pts;
    std::vector<double> t;
    for (int i = 0; i < src.mooring->lineCount(); ++i) {
      src.mooring->linePolyline(i, pts, t);
      if (pts.empty()) continue;
      std::vector<std::int32_t> ids;
      for (std::size_t q = 0; q < pts.size(); ++q) {
        ids.push_back(std::int32_t(d.points.size()));
        d.points.push_back(pts[q]);
        tension.push_back(t[q]);
      }
      d.lines.add(ids.begin(), ids.end());
      lineIndex.push_back(i + 1);
    }
    d.pointData = {vtk::floatField("tension_N", tension)};
    d.cellData = {vtk::int32Field("line", lineIndex)};
    vtk::writePolyDataVtp(block("mooring", "vtp"), d);
  }

  const fs::path vtm = m_dir / "vtk" / numbered("scene", k, "vtm");
  vtk::writeMultiBlock(vtm, blocks);
  m_lastBytes = fs::file_size(vtm);
  for (const auto& b : blocks) m_lastBytes += fs::file_size(m_dir / "vtk" / b.second);
  m_times.push_back(time);
  writeIndex(m_dir / "scene.pvd", m_times, "scene", "vtm");
  if (src.particles) writeIndex(m_dir / "particles.pvd", m_times, "particles", "vtu");
}

}  // namespace icebond::scenes
