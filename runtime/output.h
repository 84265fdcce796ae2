#pragma once
// Run outputs: CSV time series (units in column names) and VTK particle snapshots (.vtu + .pvd; the
// coupled scenes write multiblock snapshots, runtime/scene_snapshots.h).
// Both flush as they go, so a run that stops early keeps everything written so far.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "ice/particle_store.h"

namespace icebond::scenes {

class CsvWriter {
 public:
  // append: continue an existing file (a resumed run): no header is written.
  CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns, bool append = false);
  // One row; the value count must equal the column count.
  void row(const std::vector<double>& values);
  const std::vector<std::string>& columns() const { return m_columns; }
  std::size_t rows() const { return m_rows; }
  void flush() { m_out.flush(); }

 private:
  std::filesystem::path m_file;
  std::ofstream m_out;
  std::vector<std::string> m_columns;
  std::size_t m_rows = 0;
};

// Writes DIR/particles_NNNNNN.vtu snapshots and keeps DIR/particles.pvd (ParaView) up to date.
class VtkSeriesWriter {
 public:
  explicit VtkSeriesWriter(std::filesystem::path dir, std::string stem = "particles");
  // Optional extra per-particle scalar fields (name, values), e.g. intact bond count.
  void write(double time, const ice::ParticleStore& particles,
             const std::vector<std::pair<std::string, const std::vector<double>*>>& scalars = {});
  std::size_t snapshots() const { return m_times.size(); }
  const std::vector<double>& times() const { return m_times; }
  // A resumed run: the snapshots written before its checkpoint (their times); later ones are rewritten.
  void restore(const std::vector<double>& times);

 private:
  std::filesystem::path m_dir;
  std::string m_stem;
  std::vector<double> m_times;
  std::vector<std::string> m_files;
};

// Reads the key=value lines of a file that SummaryWriter (or the calibration) wrote: keys and values
// as written, '#' lines and lines without '=' skipped; a missing file gives an empty map.
std::map<std::string, std::string> readKeyValues(const std::filesystem::path& file);

// Writes key = value lines (summary.ini).
class SummaryWriter {
 public:
  explicit SummaryWriter(const std::filesystem::path& file, const std::string& header);
  void add(const std::string& key, double value, const std::string& comment = "");
  void add(const std::string& key, const std::string& value, const std::string& comment = "");

 private:
  std::ofstream m_out;
};

}  // namespace icebond::scenes
