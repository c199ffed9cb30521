#include "tests/test_util.h"

#include "core/geometry/quad_shape.h"

#include <algorithm>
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

// A plate [0,n]x[0,1]x[0,1] with n round holes of radius 0.25 (16 segments) through it, one per
// unit cell; hole walls have `layers` rows of triangles.
double bbox_diagonal(const IndexedMesh& mesh) {
  Vec3 lo = mesh.points[0], hi = mesh.points[0];
  for (const Vec3& p : mesh.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

IndexedMesh make_plate_with_holes(int n, int layers) {
  constexpr double kPi = 3.14159265358979323846;
  IndexedMesh m;
  std::map<std::array<int, 3>, std::uint32_t> welded;  // (4x, 4y, layer) of square points
  auto square_point = [&](int cell, int k, int layer) {
    int ix = 0, iy = 0;
    if (k < 4) {
      ix = k;
    } else if (k < 8) {
      ix = 4;
      iy = k - 4;
    } else if (k < 12) {
      ix = 4 - (k - 8);
      iy = 4;
    } else {
      iy = 4 - (k - 12);
    }
    const std::array<int, 3> key{4 * cell + ix, iy, layer};
    const auto it = welded.find(key);
    if (it != welded.end()) return it->second;
    const auto id = static_cast<std::uint32_t>(m.points.size());
    m.points.emplace_back(key[0] / 4.0, key[1] / 4.0, layer == 0 ? 0.0 : 1.0);
    welded.emplace(key, id);
    return id;
  };
  for (int c = 0; c < n; ++c) {
    // Circle points: ring r (0 = bottom .. layers = top), angle of square point k.
    const auto circle0 = static_cast<std::uint32_t>(m.points.size());
    for (int r = 0; r <= layers; ++r)
      for (int k = 0; k < 16; ++k) {
        const double a = -0.75 * kPi + 2 * kPi * k / 16;
        m.points.emplace_back(c + 0.5 + 0.25 * std::cos(a), 0.5 + 0.25 * std::sin(a), static_cast<double>(r) / layers);
      }
    auto circle = [&](int k, int r) { return circle0 + static_cast<std::uint32_t>(r * 16 + (k % 16)); };
    for (int k = 0; k < 16; ++k) {
      const int k1 = (k + 1) % 16;
      for (int top = 0; top < 2; ++top) {
        const int layer = top;
        const std::uint32_t s0 = square_point(c, k, layer), s1 = square_point(c, k1, layer);
        const std::uint32_t c0 = circle(k, top ? layers : 0), c1 = circle(k1, top ? layers : 0);
        if (top) {
          m.add_face({s0, s1, c1});
          m.add_face({s0, c1, c0});
        } else {
          m.add_face({s0, c1, s1});
          m.add_face({s0, c0, c1});
        }
      }
      for (int r = layers; r > 0; --r) {  // hole wall, facing the hole's axis
        m.add_face({circle(k, r), circle(k1, r), circle(k1, r - 1)});
        m.add_face({circle(k, r), circle(k1, r - 1), circle(k, r - 1)});
      }
      const bool outer = k < 4 || (k >= 8 && k < 12) || (k >= 4 && k < 8 && c == n - 1) || (k >= 12 && c == 0);
      if (outer) {
        const std::uint32_t t0 = square_point(c, k, 1), t1 = square_point(c, k1, 1);
        const std::uint32_t b0 = square_point(c, k, 0), b1 = square_point(c, k1, 0);
        m.add_face({t1, t0, b0});
        m.add_face({t1, b0, b1});
      }
    }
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

double min_scaled_jacobian(const SubmeshQuads& quads) {
  double worst = 1;
  for (const auto& f : quads.quads)
    worst = std::min(worst, quad_scaled_jacobian(quads.points[f[0]], quads.points[f[1]], quads.points[f[2]], quads.points[f[3]]));
  return worst;
}

}  // namespace dcquad::testing
