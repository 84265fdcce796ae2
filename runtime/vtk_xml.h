#pragma once
// VTK XML files (VTK File Formats, "XML File Formats": .vtu UnstructuredGrid, .vtp PolyData, .vtm
// vtkMultiBlockDataSet, .pvd Collection), binary inline: each DataArray is base64 of a UInt64 byte
// count, then base64 of the little-endian values, encoded separately as VTK's own writer does. Fields
// are Float32 (7 significant digits: pictures, not results; the CSV files carry the numbers), ids
// Int64, points Float32 in metres. A file is written whole and closed before its index names it, so
// an index never points at a half-written file.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace icebond::scenes::vtk {

// One DataArray: Float32 components from doubles, or Int64 / Int32 / UInt8 values.
struct Field {
  std::string name;
  int components = 1;
  std::vector<float> f32;
  std::vector<std::int64_t> i64;
  std::vector<std::int32_t> i32;
  std::vector<std::uint8_t> u8;
  std::size_t tuples() const;
};
Field floatField(std::string name, const std::vector<double>& values);
Field vectorField(std::string name, const std::vector<Eigen::Vector3d>& values);
Field int64Field(std::string name, std::vector<std::int64_t> values);
Field int32Field(std::string name, std::vector<std::int32_t> values);

// Cells of a PolyData: offsets[c] is the end of cell c in connectivity (VTK's convention).
struct Cells {
  std::vector<std::int32_t> connectivity, offsets;
  void add(std::initializer_list<std::int32_t> points);
  template <class It>
  void add(It begin, It end) {
    connectivity.insert(connectivity.end(), begin, end);
    offsets.push_back(std::int32_t(connectivity.size()));
  }
  std::size_t size() const { return offsets.size(); }
};

// A PolyData piece: points, and vertices, lines or polygons (one kind each, any may be empty).
struct PolyData {
  std::vector<Eigen::Vector3d> points;
  Cells verts, lines, polys;
  std::vector<Field> pointData, cellData;
};

// Points as VTK_VERTEX cells of an UnstructuredGrid (particles: ParaView's Point Gaussian or glyphs).
void writePointCloudVtu(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Field>& pointData);
void writePolyDataVtp(const std::filesystem::path& file, const PolyData& data);

// A .vtm over named blocks (file names relative to the .vtm's folder).
void writeMultiBlock(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::string>>& blocks);
// A .pvd over time (file names relative to the .pvd's folder).
void writeCollection(const std::filesystem::path& file, const std::vector<double>& times,
                     const std::vector<std::string>& files);

std::string base64(const void* data, std::size_t bytes);

}  // namespace icebond::scenes::vtk
