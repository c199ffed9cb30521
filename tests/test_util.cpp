#include "tests/test_util.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <random>
#include <fstream>
#include <map>

namespace dcquad::testing {

std::string mesh_path(const std::string& file_name) {
  return std::string(DCQUAD_MESH_DIR) + "/" + file_name;
}

bool mesh_exists(const std::string& file_name) {
  return std::filesystem::exists(mesh_path(file_name));
}

IndexedMesh make_grid(int nx, int ny, bool triangles) {
  IndexedMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.points.emplace_back(i, j, 0.0);
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (triangles) {
        m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        m.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return m;
}

IndexedMesh make_cube(int n, bool triangles) {
  IndexedMesh m;
  std::map<std::array<long, 3>, std::uint32_t> index;  // welds shared edge vertices
  auto vertex = [&](const Vec3& p) {
    std::array<long, 3> key{std::lround(p.x() * n), std::lround(p.y() * n), std::lround(p.z() * n)};
    auto [it, inserted] = index.emplace(key, static_cast<std::uint32_t>(m.points.size()));
    if (inserted) m.points.push_back(p);
    return it->second;
  };
  // Each face: origin o, axes u and v with u x v pointing outward.
  const std::array<std::array<Vec3, 3>, 6> faces{{
      {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0)},  // z = 0, normal -z
      {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0)},  // z = 1, normal +z
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)},  // y = 0, normal -y
      {Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 0)},  // y = 1, normal +y
      {Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0)},  // x = 0, normal -x
      {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)},  // x = 1, normal +x
  }};
  for (const auto& [o, u, v] : faces) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto p = [&](int a, int b) { return vertex(o + u * (double(a) / n) + v * (double(b) / n)); };
        const std::uint32_t a = p(i, j), b = p(i + 1, j), c = p(i + 1, j + 1), d = p(i, j + 1);
        if (triangles) {
          m.add_face({a, b, c});
          m.add_face({a, c, d});
        } else {
          m.add_face({a, b, c, d});
        }
      }
  }
  return m;
}

IndexedMesh make_icosphere(int level) {
  IndexedMesh m;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Vec3, 12> v{{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                               {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}}};
  for (const auto& p : v) m.points.push_back(p.normalized());
  std::vector<std::array<std::uint32_t, 3>> tris{
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      auto key = std::minmax(a, b);
      auto [it, inserted] = mid.emplace(key, static_cast<std::uint32_t>(m.points.size()));
      if (inserted) m.points.push_back((m.points[a] + m.points[b]).normalized());
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    for (const auto& [a, b, c] : tris) {
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    tris.swap(next);
  }
  for (const auto& t3 : tris) m.add_face(t3.begin(), t3.end());
  return m;
}

IndexedMesh make_open_cylinder(int nu, int nv, double height) {
  IndexedMesh m;
  const double kPi = 3.14159265358979323846;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * kPi * i / nu;
      m.points.emplace_back(std::cos(a), std::sin(a), height * j / nv);
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path make_temp_dir(const std::string& prefix, const std::string& tag) {
  std::random_device rd;
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "-" + tag + "-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace dcquad::testing
