#pragma once
// The coupled scenes' ParaView snapshots (--vtk-every N): at each snapshot k one multiblock file
// DIR/vtk/scene_<k>.vtm with the blocks
//   particles  (vtk/particles_<k>.vtu)  velocity, angular velocity, radius, intact bonds, piece id, id
//   hull       (vtk/hull_<k>.vtp)       the hull's Bullet shapes as a closed surface at the current pose
//   mooring    (vtk/mooring_<k>.vtp)    one polyline per line, tension at each point
//   bonds      (vtk/bonds_<k>.vtp)      intact bonds as lines: sigma/sigma_c, tau/tau_c (vtk-bonds = yes)
//   breaks     (vtk/breaks_<k>.vtp)     bonds broken since the previous snapshot, as points: mode, time
// and the time index DIR/scene.pvd over the .vtm files; DIR/particles.pvd indexes the particle blocks
// alone. A block whose source is absent (no mooring lines) is left out. Sizes: docs/visualisation.md.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "hydro/triangle_mesh.h"

class btCollisionObject;

namespace icebond::ice {
struct ParticleStore;
class BondSystem;
}  // namespace icebond::ice
namespace icebond::mooring {
class MooringSystem;
}

namespace icebond::scenes {

struct SnapshotOptions {
  bool bondLines = true;  // the bonds block (about 2/3 of a snapshot's bytes)
  int stride = 1;         // every stride-th particle (by index), and the bonds between written particles
  int circleSegments = 96;  // hull surface: segments per circle
};

// What one snapshot shows; a null member leaves its block out.
struct SnapshotSources {
  const ice::ParticleStore* particles = nullptr;
  const ice::BondSystem* bonds = nullptr;
  const btCollisionObject* hull = nullptr;  // its collision shape at its world transform
  const mooring::MooringSystem* mooring = nullptr;
};

class SceneSnapshotWriter {
 public:
  // Throws ParameterError for a stride < 1.
  SceneSnapshotWriter(std::filesystem::path outDir, SnapshotOptions options);
  void write(double time, const SnapshotSources& sources);
  std::size_t snapshots() const { return m_times.size(); }
  const std::vector<double>& times() const { return m_times; }
  // A resumed run: the snapshots written before its checkpoint (their times); later ones are rewritten.
  void restore(const std::vector<double>& times);
  // The bytes of the last snapshot's files (all blocks).
  std::uintmax_t lastSnapshotBytes() const { return m_lastBytes; }

 private:
  std::filesystem::path m_dir;
  SnapshotOptions m_options;
  std::vector<double> m_times;
  hydro::TriangleMesh m_hullSurface;  // shape frame, made at the first snapshot
  bool m_hullSurfaceMade = false;
  std::uintmax_t m_lastBytes = 0;
  // scratch
  std::vector<std::int32_t> m_written;  // particle index -> point index in the snapshot (-1: not written)
  std::vector<double> m_intact, m_piece;
};

}  // namespace icebond::scenes
