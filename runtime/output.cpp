#include "runtime/output.h"

#include <cstdio>
#include <iomanip>
#include <stdexcept>

#include "common/file_error.h"
#include "runtime/vtk_xml.h"

namespace icebond::scenes {

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns, bool append)
    : m_file(file), m_out(file, append ? std::ios::app : std::ios::trunc), m_columns(std::move(columns)) {
  if (!m_out) throw FileError("cannot write '" + file.string() + "'");
  if (!append) {
    for (std::size_t c = 0; c < m_columns.size(); ++c) m_out << (c ? "," : "") << m_columns[c];
    m_out << "\n";
  }
  m_out << std::setprecision(10);
  m_out.flush();
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != m_columns.size())
    throw std::logic_error("CSV row for '" + m_file.string() + "' has " + std::to_string(values.size()) +
                           " values for " + std::to_string(m_columns.size()) + " columns");
  for (std::size_t c = 0; c < values.size(); ++c) m_out << (c ? "," : "") << values[c];
  m_out << "\n";
  if (++m_rows % 64 == 0) m_out.flush();
}

VtkSeriesWriter::VtkSeriesWriter(std::filesystem::path dir, std::string stem)
    : m_dir(std::move(dir)), m_stem(std::move(stem)) {}

void VtkSeriesWriter::restore(const std::vector<double>& times) {
  m_times = times;
  m_files.clear();
  char name[64];
  for (std::size_t k = 0; k < times.size(); ++k) {
    std::snprintf(name, sizeof(name), "%s_%06zu.vtu", m_stem.c_str(), k);
    m_files.push_back(name);
  }
}

void VtkSeriesWriter::write(double time, const ice::ParticleStore& p,
                            const std::vector<std::pair<std::string, const std::vector<double>*>>& scalars) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s_%06zu.vtu", m_stem.c_str(), m_times.size());
  std::vector<vtk::Field> fields = {vtk::floatField("radius_m", p.radius), vtk::vectorField("velocity_m_per_s", p.velocity),
                                    vtk::vectorField("angular_velocity_rad_per_s", p.angularVelocity)};
  for (const auto& [field, values] : scalars) fields.push_back(vtk::floatField(field, *values));
  vtk::writePointCloudVtu(m_dir / name, p.position, fields);
  m_times.push_back(time);
  m_files.push_back(name);
  // rewritten every time: it stays valid if the run stops
  vtk::writeCollection(m_dir / (m_stem + ".pvd"), m_times, m_files);
}

std::map<std::string, std::string> readKeyValues(const std::filesystem::path& file) {
  std::map<std::string, std::string> m;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq != std::string::npos) m[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return m;
}

SummaryWriter::SummaryWriter(const std::filesystem::path& file, const std::string& header) : m_out(file) {
  if (!m_out) throw FileError("cannot write '" + file.string() + "'");
  m_out << "# " << header << "\n" << std::setprecision(10);
}

void SummaryWriter::add(const std::string& key, double value, const std::string& comment) {
  if (!comment.empty()) m_out << "# " << comment << "\n";
  m_out << key << "=" << value << "\n";
  m_out.flush();
}

void SummaryWriter::add(const std::string& key, const std::string& value, const std::string& comment) {
  if (!comment.empty()) m_out << "# " << comment << "\n";
  m_out << key << "=" << value << "\n";
  m_out.flush();
}

}  // namespace icebond::scenes
