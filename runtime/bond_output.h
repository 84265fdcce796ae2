#pragma once
// DIR/broken_bonds.csv for every run with bonds: one row per broken bond, in the order they broke.
// Columns: time_s, particle_i, particle_j (particle ids: creation order, = index until any is removed), x_m, y_m, z_m, mode (tension | shear | none for scripted
// cuts), sigma_Pa, tau_Pa (the criterion's stress measures at the break). Flushed as it goes.
#include <cstddef>
#include <filesystem>
#include <fstream>

#include "ice/bond_system.h"

namespace icebond::scenes {

class BrokenBondsWriter {
 public:
  // append: continue an existing file (a resumed run) whose first `written` events are in it.
  explicit BrokenBondsWriter(const std::filesystem::path& file, bool append = false, std::size_t written = 0);
  // Writes the events of `bonds` not written yet; returns how many it wrote.
  std::size_t write(const ice::BondSystem& bonds);
  std::size_t rows() const { return m_written; }

 private:
  std::filesystem::path m_file;
  std::ofstream m_out;
  std::size_t m_written = 0;
};

}  // namespace icebond::scenes
