#include "sph/TriangleMesh.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sph {

MeshMassProperties massProperties(const TriangleMesh& mesh) {
  // Tetrahedron (0, a, b, c) of signed volume V = a . (b x c) / 6 has first
  // moment V (a + b + c) / 4 and second moment
  //   int x x^T dV = V / 20 (a a^T + b b^T + c c^T + s s^T),  s = a + b + c.
  double volume = 0;
  Vec3d first = Vec3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Vec3d a = mesh.vertices[t[0]].cast<double>();
    const Vec3d b = mesh.vertices[t[1]].cast<double>();
    const Vec3d c = mesh.vertices[t[2]].cast<double>();
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vec3d s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MeshMassProperties p;
  p.volume = volume;
  if (volume <= 0) return p;
  p.centroid = first / volume;
  const Eigen::Matrix3d central = second - volume * p.centroid * p.centroid.transpose();
  p.inertia = central.trace() * Eigen::Matrix3d::Identity() - central;
  return p;
}

TriangleMesh readObjFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read mesh file '" + path.string() + "'");
  TriangleMesh mesh;
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("mesh file '" + path.string() + "', line " + std::to_string(number) + ": " + what);
  };
  std::vector<std::uint32_t> face;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    std::string tag;
    if (!(fields >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      double x, y, z;
      if (!(fields >> x >> y >> z)) fail("a vertex needs three numbers");
      mesh.vertices.emplace_back(Real(x), Real(y), Real(z));
    } else if (tag == "f") {
      face.clear();
      std::string corner;
      while (fields >> corner) {
        long index = 0;
        try {
          index = std::stol(corner.substr(0, corner.find('/')));
        } catch (const std::exception&) {
          fail("bad face index '" + corner + "'");
        }
        if (index < 0) index += long(mesh.vertices.size()) + 1;  // relative indices
        if (index < 1 || index > long(mesh.vertices.size())) fail("face index " + corner + " names no vertex");
        face.push_back(std::uint32_t(index - 1));
      }
      if (face.size() < 3) fail("a face needs at least three vertices");
      for (std::size_t k = 1; k + 1 < face.size(); ++k) mesh.triangles.push_back({face[0], face[k], face[k + 1]});
    }
  }
  if (mesh.triangles.empty()) throw std::invalid_argument("mesh file '" + path.string() + "' has no faces");
  return mesh;
}

}  // namespace sph
