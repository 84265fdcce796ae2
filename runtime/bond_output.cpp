#include "runtime/bond_output.h"

#include <iomanip>
#include <stdexcept>

#include "common/file_error.h"

namespace icebond::scenes {

BrokenBondsWriter::BrokenBondsWriter(const std::filesystem::path& file, bool append, std::size_t written)
    : m_file(file), m_out(file, append ? std::ios::app : std::ios::trunc), m_written(append ? written : 0) {
  if (!m_out) throw FileError("cannot write '" + file.string() + "'");
  if (!append) m_out << "time_s,particle_i,particle_j,x_m,y_m,z_m,mode,sigma_Pa,tau_Pa\n";
  m_out << std::setprecision(10);
  m_out.flush();
}

std::size_t BrokenBondsWriter::write(const ice::BondSystem& bonds) {
  const auto& events = bonds.events();
  std::size_t n = 0;
  for (; m_written < events.size(); ++m_written, ++n) {
    const ice::BondBreakEvent& e = events[m_written];
    m_out << e.time << "," << e.first << "," << e.second << "," << e.position.x() << "," << e.position.y() << ","
          << e.position.z() << "," << ice::bondFailureModeName(e.mode) << "," << e.sigma << "," << e.tau << "\n";
  }
  if (n) m_out.flush();
  return n;
}

}  // namespace icebond::scenes
