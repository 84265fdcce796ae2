#include "runtime/vtk_xml.h"

#include <cstring>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "common/file_error.h"

namespace icebond::scenes::vtk {

std::size_t Field::tuples() const {
  const std::size_t n = !f32.empty() ? f32.size() : !i64.empty() ? i64.size() : !i32.empty() ? i32.size() : u8.size();
  return n / std::size_t(components);
}

Field floatField(std::string name, const std::vector<double>& values) {
  Field f;
  f.name = std::move(name);
  f.f32.assign(values.begin(), values.end());
  return f;
}

Field vectorField(std::string name, const std::vector<Eigen::Vector3d>& values) {
  Field f;
  f.name = std::move(name);
  f.components = 3;
  f.f32.reserve(3 * values.size());
  for (const auto& v : values)
    for (int k = 0; k < 3; ++k) f.f32.push_back(float(v(k)));
  return f;
}

Field int64Field(std::string name, std::vector<std::int64_t> values) {
  Field f;
  f.name = std::move(name);
  f.i64 = std::move(values);
  return f;
}

Field int32Field(std::string name, std::vector<std::int32_t> values) {
  Field f;
  f.name = std::move(name);
  f.i32 = std::move(values);
  return f;
}

void Cells::add(std::initializer_list<std::int32_t> points) { add(points.begin(), points.end()); }

std::string base64(const void* data, std::size_t bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes; i += 3) {
    const unsigned v = (unsigned(p[i]) << 16) | (unsigned(p[i + 1]) << 8) | p[i + 2];
    out += table[v >> 18];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i < bytes) {
    unsigned v = unsigned(p[i]) << 16;
    if (i + 1 < bytes) v |= unsigned(p[i + 1]) << 8;
    out += table[v >> 18];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

static_assert(sizeof(float) == 4, "VTK Float32");

template <class T>
void array(std::ostream& out, const char* type, const std::string& name, int components, const std::vector<T>& v) {
  out << "<DataArray type=\"" << type << "\"";
  if (!name.empty()) out << " Name=\"" << name << "\"";
  if (components != 1) out << " NumberOfComponents=\"" << components << "\"";
  out << " format=\"binary\">\n";
  const std::uint64_t bytes = v.size() * sizeof(T);
  out << base64(&bytes, sizeof(bytes)) << base64(v.data(), bytes) << "\n</DataArray>\n";
}

void field(std::ostream& out, const Field& f) {
  if (!f.f32.empty() || (f.i64.empty() && f.i32.empty() && f.u8.empty()))
    array(out, "Float32", f.name, f.components, f.f32);
  else if (!f.i64.empty())
    array(out, "Int64", f.name, f.components, f.i64);
  else if (!f.i32.empty())
    array(out, "Int32", f.name, f.components, f.i32);
  else
    array(out, "UInt8", f.name, f.components, f.u8);
}

void points(std::ostream& out, const std::vector<Eigen::Vector3d>& p) {
  out << "<Points>\n";
  field(out, vectorField("", p));
  out << "</Points>\n";
}

void fields(std::ostream& out, const char* tag, const std::vector<Field>& list, std::size_t expected) {
  out << "<" << tag << ">\n";
  for (const auto& f : list) {
    if (f.tuples() != expected)
      throw std::logic_error("VTK field '" + f.name + "' has " + std::to_string(f.tuples()) + " tuples for " +
                             std::to_string(expected));
    field(out, f);
  }
  out << "</" << tag << ">\n";
}

std::ofstream open(const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw FileError("cannot write '" + file.string() + "'");
  return out;
}

void close(std::ofstream& out, const std::filesystem::path& file) {
  out.close();
  if (!out) throw FileError("writing '" + file.string() + "' failed (disk full?)");
}

const char* kHeader = "<?xml version=\"1.0\"?>\n";
const char* kVtkFile = "version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"";

}  // namespace

void writePointCloudVtu(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& p,
                        const std::vector<Field>& pointData) {
  auto out = open(file);
  const std::size_t n = p.size();
  out << kHeader << "<VTKFile type=\"UnstructuredGrid\" " << kVtkFile << ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << n << "\" NumberOfCells=\"" << n << "\">\n";
  points(out, p);
  std::vector<std::int64_t> ids(n), ends(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = std::int64_t(i), ends[i] = std::int64_t(i + 1);
  out << "<Cells>\n";
  array(out, "Int64", "connectivity", 1, ids);
  array(out, "Int64", "offsets", 1, ends);
  array(out, "UInt8", "types", 1, std::vector<std::uint8_t>(n, 1));  // VTK_VERTEX
  out << "</Cells>\n";
  fields(out, "PointData", pointData, n);
  out << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  close(out, file);
}

void writePolyDataVtp(const std::filesystem::path& file, const PolyData& d) {
  auto out = open(file);
  const std::size_t cells = d.verts.size() + d.lines.size() + d.polys.size();
  out << kHeader << "<VTKFile type=\"PolyData\" " << kVtkFile << ">\n<PolyData>\n<Piece NumberOfPoints=\""
      << d.points.size() << "\" NumberOfVerts=\"" << d.verts.size() << "\" NumberOfLines=\"" << d.lines.size()
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << d.polys.size() << "\">\n";
  points(out, d.points);
  const std::pair<const char*, const Cells*> kinds[] = {{"Verts", &d.verts}, {"Lines", &d.lines}, {"Polys", &d.polys}};
  for (const auto& [tag, c] : kinds) {
    out << "<" << tag << ">\n";
    array(out, "Int32", "connectivity", 1, c->connectivity);
    array(out, "Int32", "offsets", 1, c->offsets);
    out << "</" << tag << ">\n";
  }
  fields(out, "PointData", d.pointData, d.points.size());
  fields(out, "CellData", d.cellData, cells);
  out << "</Piece>\n</PolyData>\n</VTKFile>\n";
  close(out, file);
}

void writeMultiBlock(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::string>>& blocks) {
  auto out = open(file);
  out << kHeader << "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\">\n<vtkMultiBlockDataSet>\n";
  for (std::size_t k = 0; k < blocks.size(); ++k)
    out << "<DataSet index=\"" << k << "\" name=\"" << blocks[k].first << "\" file=\"" << blocks[k].second << "\"/>\n";
  out << "</vtkMultiBlockDataSet>\n</VTKFile>\n";
  close(out, file);
}

void writeCollection(const std::filesystem::path& file, const std::vector<double>& times,
                     const std::vector<std::string>& files) {
  // written beside and renamed over: the index stays valid if the run stops while it is written
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    auto out = open(tmp);
    out << std::setprecision(10) << kHeader << "<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (std::size_t k = 0; k < times.size(); ++k)
      out << "<DataSet timestep=\"" << times[k] << "\" part=\"0\" file=\"" << files[k] << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
    close(out, tmp);
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace icebond::scenes::vtk
