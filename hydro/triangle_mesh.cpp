#include "hydro/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "common/decimal.h"
#include "common/validation.h"

namespace icebond::hydro {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& what) {
  throw ParameterError("mesh file " + file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

double finite(const std::filesystem::path& file, int line, const std::string& word) {
  double v = 0.0;
  if (parseDecimal(word, v) != DecimalParse::Ok) fail(file, line, "'" + word + "' is not a finite number");
  return v;
}

TriangleMesh readObj(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) fail(file, 0, "cannot be opened");
  TriangleMesh m;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream s(line);
    std::string tag;
    if (!(s >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      std::string x, y, z;
      if (!(s >> x >> y >> z)) fail(file, n, "a vertex needs x y z");
      m.vertices.emplace_back(finite(file, n, x), finite(file, n, y), finite(file, n, z));
    } else if (tag == "f") {
      std::vector<int> idx;
      for (std::string w; s >> w;) {
        const std::string first = w.substr(0, w.find('/'));
        const double v = finite(file, n, first);
        if (v != std::floor(v) || v == 0) fail(file, n, "'" + w + "' is not a vertex index");
        // checked as a double first: a huge index must not reach the int conversion (undefined behaviour)
        if (std::abs(v) > double(m.vertices.size())) fail(file, n, "vertex index " + first + " does not exist (yet)");
        const int k = v > 0 ? int(v) - 1 : int(m.vertices.size()) + int(v);
        idx.push_back(k);
      }
      if (idx.size() < 3) fail(file, n, "a face needs at least three vertices");
      for (std::size_t k = 1; k + 1 < idx.size(); ++k) m.triangles.push_back({idx[0], idx[k], idx[k + 1]});
    }
  }
  return m;
}

TriangleMesh readStl(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, 0, "cannot be opened");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TriangleMesh m;
  std::map<std::array<double, 3>, int> index;  // equal vertices merged
  auto vertex = [&](double x, double y, double z) {
    const std::array<double, 3> key{x, y, z};
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    m.vertices.emplace_back(x, y, z);
    return index[key] = int(m.vertices.size()) - 1;
  };
  const bool ascii = bytes.rfind("solid", 0) == 0 && bytes.find("facet") != std::string::npos &&
                     bytes.find('\0') == std::string::npos;
  if (ascii) {
    std::istringstream s(bytes);
    std::string line;
    std::vector<int> facet;
    for (int n = 1; std::getline(s, line); ++n) {
      std::istringstream w(line);
      std::string tag;
      if (!(w >> tag)) continue;
      if (tag == "vertex") {
        std::string x, y, z;
        if (!(w >> x >> y >> z)) fail(file, n, "a vertex needs x y z");
        facet.push_back(vertex(finite(file, n, x), finite(file, n, y), finite(file, n, z)));
      } else if (tag == "endfacet") {
        if (facet.size() != 3) fail(file, n, "a facet needs three vertices, has " + std::to_string(facet.size()));
        m.triangles.push_back({facet[0], facet[1], facet[2]});
        facet.clear();
      }
    }
    return m;
  }
  if (bytes.size() < 84) fail(file, 0, "is neither ASCII STL nor a binary STL of at least 84 bytes");
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  if (bytes.size() != 84 + 50 * std::size_t(count))
    fail(file, 0, "binary STL of " + std::to_string(count) + " triangles must be " +
                      std::to_string(84 + 50 * std::size_t(count)) + " bytes, is " + std::to_string(bytes.size()));
  for (std::uint32_t t = 0; t < count; ++t) {
    float f[12];
    std::memcpy(f, bytes.data() + 84 + 50 * std::size_t(t), sizeof(f));
    int v[3];
    for (int k = 0; k < 3; ++k) {
      const double x = f[3 + 3 * k], y = f[4 + 3 * k], z = f[5 + 3 * k];
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        fail(file, 0, "triangle " + std::to_string(t + 1) + " has a non-finite vertex");
      v[k] = vertex(x, y, z);
    }
    m.triangles.push_back({v[0], v[1], v[2]});
  }
  return m;
}

// Sums f(p) n_z dA over the part of triangle (a, b, c) below z = 0; f a polynomial of degree <= 2.
template <class F>
double wettedIntegral(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, F f) {
  // the clipped polygon (z <= 0), in the triangle's order
  Eigen::Vector3d poly[4];
  int n = 0;
  const Eigen::Vector3d p[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d &u = p[k], &v = p[(k + 1) % 3];
    if (u.z() <= 0) poly[n++] = u;
    if ((u.z() < 0) != (v.z() < 0) && u.z() != v.z()) {
      const double s = u.z() / (u.z() - v.z());
      Eigen::Vector3d x = u + s * (v - u);
      x.z() = 0.0;
      if (n < 4 && !(u.z() == 0 || v.z() == 0)) poly[n++] = x;
    }
  }
  double sum = 0.0;
  for (int k = 1; k + 1 < n; ++k) {
    const Eigen::Vector3d &q0 = poly[0], &q1 = poly[k], &q2 = poly[k + 1];
    const double nzArea = 0.5 * (q1 - q0).cross(q2 - q0).z();
    // edge midpoints: exact for polynomials of degree 2 on a triangle
    sum += nzArea * (f(0.5 * (q0 + q1)) + f(0.5 * (q1 + q2)) + f(0.5 * (q2 + q0))) / 3.0;
  }
  return sum;
}

}  // namespace

TriangleMesh readTriangleMesh(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  TriangleMesh m;
  if (ext == ".obj") m = readObj(file);
  else if (ext == ".stl") m = readStl(file);
  else fail(file, 0, "has extension '" + ext + "'; allowed: .obj, .stl");
  if (m.triangles.empty()) fail(file, 0, "holds no triangles");
  return m;
}

void checkClosedMesh(const TriangleMesh& mesh, const std::string& label) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a == b) throw ParameterError(label + ": a triangle has two equal vertices");
      if (++directed[{a, b}] > 1)
        throw ParameterError(label + ": edge " + std::to_string(a + 1) + "-" + std::to_string(b + 1) +
                             " is used twice in the same direction (faces not consistently oriented)");
    }
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first}))
      throw ParameterError(label + ": edge " + std::to_string(e.first + 1) + "-" + std::to_string(e.second + 1) +
                           " has no neighbour face (the mesh is not closed)");
  double volume = 0.0;  // signed, by the divergence theorem
  for (const auto& t : mesh.triangles)
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  if (!(volume > 0))
    throw ParameterError(label + ": the enclosed volume is " + std::to_string(volume) +
                         " m^3; the faces must be counter-clockwise seen from outside");
}

bool isConvexMesh(const TriangleMesh& mesh, double tolerance) {
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    if (len == 0) continue;
    for (const auto& v : mesh.vertices)
      if ((v - a).dot(n) / len > tolerance) return false;
  }
  return true;
}

MeshHydrostatics meshHydrostatics(const TriangleMesh& mesh) {
  MeshHydrostatics h;
  double vx = 0, vy = 0, vz = 0, a = 0, ax = 0, ay = 0, axx = 0, ayy = 0, axy = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &p = mesh.vertices[t[0]], &q = mesh.vertices[t[1]], &r = mesh.vertices[t[2]];
    h.volume += wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return x.z(); });
    vx += wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return x.x() * x.z(); });
    vy += wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return x.y() * x.z(); });
    vz += wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return 0.5 * x.z() * x.z(); });
    a -= wettedIntegral(p, q, r, [](const Eigen::Vector3d&) { return 1.0; });
    ax -= wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return x.x(); });
    ay -= wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return x.y(); });
    axx -= wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return x.x() * x.x(); });
    ayy -= wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return x.y() * x.y(); });
    axy -= wettedIntegral(p, q, r, [](const Eigen::Vector3d& x) { return x.x() * x.y(); });
  }
  if (h.volume > 0) h.centreOfBuoyancy = {vx / h.volume, vy / h.volume, vz / h.volume};
  h.waterplaneArea = a;
  h.waterplaneFirstMoment = {ax, ay};
  h.waterplaneXX = axx;
  h.waterplaneYY = ayy;
  h.waterplaneXY = axy;
  return h;
}

Matrix6d MeshHydrostatics::stiffness(double density, double gravity) const {
  const double rg = density * gravity, zB = centreOfBuoyancy.z();
  Matrix6d c = Matrix6d::Zero();
  c(2, 2) = rg * waterplaneArea;
  c(2, 3) = c(3, 2) = rg * waterplaneFirstMoment.y();
  c(2, 4) = c(4, 2) = -rg * waterplaneFirstMoment.x();
  c(3, 3) = rg * (waterplaneYY + volume * zB);
  c(3, 4) = c(4, 3) = -rg * waterplaneXY;
  c(4, 4) = rg * (waterplaneXX + volume * zB);
  c(3, 5) = -rg * volume * centreOfBuoyancy.x();
  c(4, 5) = -rg * volume * centreOfBuoyancy.y();
  return c;
}

}  // namespace icebond::hydro
