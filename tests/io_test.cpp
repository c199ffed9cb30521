// Tests of core/mesh/io.h: round trips through every writable format, every real mesh of
// shared/data/meshes against the counts of its MANIFEST, and malformed inputs of every kind.

#include "core/mesh/io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

using testing::make_cube;
using testing::make_grid;
using testing::make_icosphere;
using testing::mesh_path;

// ---- helpers --------------------------------------------------------------------------------

IndexedMesh read_string(const std::string& bytes, MeshFormat format,
                        const std::string& name = "test") {
  std::istringstream in(bytes, std::ios::binary);
  return read_mesh(in, format, name);
}

std::string write_string(const IndexedMesh& mesh, MeshFormat format) {
  std::ostringstream out(std::ios::binary);
  write_mesh(out, format, mesh);
  return out.str();
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The message of the Error(kInvalidInput) that reading bytes throws ("" and a failure if none).
std::string read_error(const std::string& bytes, MeshFormat format,
                       const std::string& name = "bad.file") {
  try {
    read_string(bytes, format, name);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for input of " << bytes.size() << " bytes";
  return "";
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

void expect_same_mesh(const IndexedMesh& a, const IndexedMesh& b) {
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  ASSERT_EQ(a.num_faces(), b.num_faces());
  for (std::size_t i = 0; i < a.num_vertices(); ++i)
    for (int k = 0; k < 3; ++k) {
      // Bit-identical, so that -0.0 and NaN payloads count too.
      double x = a.points[i][k], y = b.points[i][k];
      EXPECT_EQ(std::memcmp(&x, &y, sizeof(double)), 0)
          << "vertex " << i << ": " << x << " vs " << y;
    }
  EXPECT_EQ(a.face_offsets, b.face_offsets);
  EXPECT_EQ(a.face_vertices, b.face_vertices);
}

// A mesh of polygons of degree 3 to 6 with awkward coordinates.
IndexedMesh make_polygons() {
  IndexedMesh m;
  const double values[] = {
      1.0 / 3.0, -0.0, 1e-300, 1e300, 0.1, -2.5e-7, 123456789.123456789, std::nextafter(1.0, 2.0),
      5e-324,    -7.0};
  for (int i = 0; i < 12; ++i)
    m.points.emplace_back(values[i % 10], values[(i * 3 + 1) % 10], values[(i * 7 + 2) % 10]);
  m.add_face({0, 1, 2});
  m.add_face({2, 1, 3, 4});
  m.add_face({4, 3, 5, 6, 7});
  m.add_face({7, 6, 8, 9, 10, 11});
  return m;
}

// Little helpers to build binary test files.
struct Bytes {
  std::string s;
  bool big = false;
  template <class T>
  Bytes& put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big) std::reverse(b, b + sizeof(T));
    s.append(b, sizeof(T));
    return *this;
  }
  Bytes& text(const std::string& t) {
    s += t;
    return *this;
  }
};

// ---- formats --------------------------------------------------------------------------------

TEST(IoFormat, FromPathIsCaseInsensitive) {
  EXPECT_EQ(format_from_path("a/b/mesh.obj"), MeshFormat::kObj);
  EXPECT_EQ(format_from_path("MESH.OFF"), MeshFormat::kOff);
  EXPECT_EQ(format_from_path("x.Ply"), MeshFormat::kPly);
  EXPECT_EQ(format_from_path("counter.unitsmm.STL"), MeshFormat::kStl);
  EXPECT_EQ(format_from_path("out.msh"), MeshFormat::kMsh);
}

TEST(IoFormat, UnknownExtensionThrowsInvalidInput) {
  for (const char* path : {"mesh.xyz", "mesh", "dir.obj/mesh", "mesh."}) {
    try {
      format_from_path(path);
      ADD_FAILURE() << path;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
      EXPECT_CONTAINS(e.what(), "extension");
    }
  }
  EXPECT_THROW(read_mesh("/tmp/whatever.xyz"), Error);
  EXPECT_THROW(write_mesh("/tmp/whatever.xyz", make_grid(1, 1)), Error);
}

// ---- round trips ----------------------------------------------------------------------------

TEST(IoRoundTrip, EveryWritableFormatKeepsMeshesExactly) {
  const IndexedMesh meshes[] = {make_grid(3, 2), make_cube(2, true), make_icosphere(2),
                                make_polygons()};
  for (MeshFormat format : {MeshFormat::kObj, MeshFormat::kOff, MeshFormat::kPly}) {
    for (const IndexedMesh& mesh : meshes) {
      SCOPED_TRACE(static_cast<int>(format));
      expect_same_mesh(read_string(write_string(mesh, format), format), mesh);
    }
  }
}

TEST(IoRoundTrip, ThroughFiles) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("dcquad_io_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const IndexedMesh mesh = make_cube(3);
  for (const char* ext : {".obj", ".off", ".ply", ".OBJ"}) {
    const std::string path = (dir / (std::string("cube") + ext)).string();
    write_mesh(path, mesh);
    expect_same_mesh(read_mesh(path), mesh);
  }
  write_mesh((dir / "cube.msh").string(), mesh);
  EXPECT_GT(std::filesystem::file_size(dir / "cube.msh"), 0u);
  std::filesystem::remove_all(dir);
}

TEST(IoRoundTrip, PlyUsesIntCountsForHugePolygons) {
  IndexedMesh m;
  std::vector<std::uint32_t> ring;
  for (int i = 0; i < 300; ++i) {
    m.points.emplace_back(std::cos(i * 0.02), std::sin(i * 0.02), 0.0);
    ring.push_back(static_cast<std::uint32_t>(i));
  }
  m.add_face(ring.begin(), ring.end());
  const std::string ply = write_string(m, MeshFormat::kPly);
  EXPECT_CONTAINS(ply, "property list int int vertex_indices");
  expect_same_mesh(read_string(ply, MeshFormat::kPly), m);
}

// Reads back what write_msh produced: nodes and elements (types 2 and 3), checking the layout.
IndexedMesh parse_msh(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "$MeshFormat");
  std::getline(in, line);
  EXPECT_EQ(line, "4.1 0 8");
  std::string word;
  IndexedMesh m;
  while (in >> word) {
    if (word == "$Entities") {
      int points, curves, surfaces, volumes;
      in >> points >> curves >> surfaces >> volumes;
      EXPECT_EQ(points + curves + volumes, 0);
      EXPECT_EQ(surfaces, 1);
    } else if (word == "$Nodes") {
      std::size_t blocks, n, min_tag, max_tag;
      in >> blocks >> n >> min_tag >> max_tag;
      EXPECT_EQ(blocks, 1u);
      int dim, tag, parametric;
      std::size_t count;
      in >> dim >> tag >> parametric >> count;
      EXPECT_EQ(dim, 2);
      EXPECT_EQ(count, n);
      for (std::size_t i = 1; i <= n; ++i) {
        std::size_t t;
        in >> t;
        EXPECT_EQ(t, i);
      }
      m.points.resize(n);
      for (auto& p : m.points) in >> p.x() >> p.y() >> p.z();
    } else if (word == "$Elements") {
      std::size_t blocks, n, min_tag, max_tag;
      in >> blocks >> n >> min_tag >> max_tag;
      std::size_t next_tag = 1;
      for (std::size_t b = 0; b < blocks; ++b) {
        int dim, entity, type;
        std::size_t count;
        in >> dim >> entity >> type >> count;
        EXPECT_EQ(dim, 2);
        EXPECT_TRUE(type == 2 || type == 3);
        for (std::size_t e = 0; e < count; ++e) {
          std::size_t t;
          in >> t;
          EXPECT_EQ(t, next_tag++);
          std::vector<std::uint32_t> v(type == 2 ? 3 : 4);
          for (auto& x : v) {
            in >> x;
            --x;
          }
          m.add_face(v.begin(), v.end());
        }
      }
      EXPECT_EQ(next_tag - 1, n);
    }
  }
  return m;
}

TEST(IoMsh, QuadAndTriangleMeshesRoundTrip) {
  for (const IndexedMesh& mesh : {make_grid(4, 3), make_icosphere(1)}) {
    const std::string text = write_string(mesh, MeshFormat::kMsh);
    EXPECT_CONTAINS(text, "$EndElements\n");
    const IndexedMesh back = parse_msh(text);
    ASSERT_EQ(back.num_vertices(), mesh.num_vertices());
    for (std::size_t i = 0; i < mesh.num_vertices(); ++i) EXPECT_EQ(back.points[i], mesh.points[i]);
    EXPECT_EQ(back.face_vertices, mesh.face_vertices);
  }
}

TEST(IoMsh, PolygonsAreFanTriangulatedAndQuadsFollowTriangles) {
  const IndexedMesh mesh = make_polygons();  // a triangle, a quad, a pentagon, a hexagon
  const std::string text = write_string(mesh, MeshFormat::kMsh);
  EXPECT_CONTAINS(text, "2 1 2 8\n");  // 1 + 3 + 4 triangles
  EXPECT_CONTAINS(text, "2 1 3 1\n");  // 1 quad
  const IndexedMesh back = parse_msh(text);
  ASSERT_EQ(back.num_faces(), 9u);
  const std::vector<std::uint32_t> expected = {0, 1, 2, 4, 3, 5, 4,  5, 6,  4,  6, 7, 7, 6,
                                               8, 7, 8, 9, 7, 9, 10, 7, 10, 11, 2, 1, 3, 4};
  EXPECT_EQ(back.face_vertices, expected);
}

TEST(IoWrite, StlIsNotAnOutputFormat) {
  try {
    write_string(make_grid(1, 1), MeshFormat::kStl);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
    EXPECT_CONTAINS(e.what(), "STL");
  }
  EXPECT_THROW(write_mesh("/tmp/never_written.stl", make_grid(1, 1)), Error);
  EXPECT_FALSE(std::filesystem::exists("/tmp/never_written.stl"));
}

TEST(IoWrite, BrokenMeshIsRefusedBeforeWriting) {
  IndexedMesh m = make_grid(1, 1);
  m.face_vertices[2] = 17;
  try {
    write_string(m, MeshFormat::kObj);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
    EXPECT_CONTAINS(e.what(), "references vertex 17");
  }
}

TEST(IoWrite, UnwritablePathsThrowIo) {
  try {
    write_mesh("/nonexistent-dir/x/mesh.obj", make_grid(2, 2));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_CONTAINS(e.what(), "/nonexistent-dir/x/mesh.obj");
  }
  if (std::filesystem::exists("/dev/full")) {
    // A stream that accepts the open but fails every write.
    std::ofstream full("/dev/full", std::ios::binary);
    try {
      write_mesh(full, MeshFormat::kObj, make_grid(40, 40));
      ADD_FAILURE();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kIo);
    }
  }
}

TEST(IoRead, MissingFileThrowsIo) {
  try {
    read_mesh("/nonexistent-dir/mesh.off");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_CONTAINS(e.what(), "/nonexistent-dir/mesh.off");
  }
}

// ---- the real meshes of shared/data/meshes --------------------------------------------------

struct RealMesh {
  const char* file;
  std::size_t vertices;
  std::size_t faces;
  Vec3 lo, hi;  // bounding box, 4 decimals (MANIFEST.md)
};

const RealMesh kRealMeshes[] = {
    {"bunny.off", 3485, 6966, {-0.0948, 0.033, -0.062}, {0.061, 0.1874, 0.0588}},
    {"fertility.off", 4494, 9000, {-75.6563, -76.5288, -36.815}, {123.535, 67.7828, 36.4514}},
    {"horse.ply", 48485, 96966, {-0.042, -0.0917, -0.0764}, {0.042, 0.0917, 0.0764}},
    {"amo.off", 90112, 180220, {-56.7811, 0.0046, -27.4148}, {55.9583, 84.9993, 34.2373}},
    {"stanford-bunny.obj", 35947, 69451, {-0.0947, 0.033, -0.0619}, {0.061, 0.1873, 0.0588}},
    {"fandisk.off", 7229, 14454, {-0.0, 12.6055, -2.6803}, {4.8279, 17.85, 0.0}},
    {"rocker-arm.obj", 10044, 20088, {-0.1517, -0.2575, -0.5}, {0.1517, 0.2575, 0.5}},
    {"t13_data.stl", 788, 1580, {-45.0, -37.807, -209.841}, {45.0, 32.0, -141.941}},
    {"cheese.off", 8629, 17786, {-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}},
    {"counter.unitsmm.STL",
     41837,
     83750,
     {-111.4899, 5.7792, 255.8602},
     {193.3101, 310.188, 281.6984}},
    {"1002_tray_bottom.STL", 2216, 4520, {0.0, 0.0, -355.6}, {355.6, 3.175, 0.0}},
    {"flange.stl", 3228, 6468, {-0.026, -0.0275, -0.0238}, {0.026, 0.0225, 0.0023}},
    {"face.obj", 25905, 51712, {-12.1265, 147.778, -15.0857}, {12.1265, 181.968, 11.2667}},
    {"aneurysm_data.stl", 10204, 20294, {-18.5442, -26.1402, -15.0592}, {36.111, 25.2013, 43.9261}},
    {"teapot.obj", 3644, 6320, {-3.0, 0.0, -2.0}, {3.434, 3.15, 2.0}},
    {"cycloidal.ply", 21384, 43368, {0.2395, -0.3386, 0.8106}, {2.1145, 1.536, 1.9176}},
};

TEST(IoRealMeshes, CountsAndBoundingBoxesMatchManifest) {
  for (const RealMesh& r : kRealMeshes) {
    SCOPED_TRACE(r.file);
    if (!testing::mesh_exists(r.file)) {
      GTEST_SKIP() << "shared mesh " << r.file << " not present";
    }
    const IndexedMesh m = read_mesh(mesh_path(r.file));
    EXPECT_EQ(m.num_vertices(), r.vertices);
    EXPECT_EQ(m.num_faces(), r.faces);
    for (std::size_t f = 0; f < m.num_faces(); ++f) ASSERT_EQ(m.face_degree(f), 3u);
    Vec3 lo = m.points.front(), hi = lo;
    for (const Vec3& p : m.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(lo[k], r.lo[k], 6e-5 * std::max(1.0, std::abs(r.lo[k])));
      EXPECT_NEAR(hi[k], r.hi[k], 6e-5 * std::max(1.0, std::abs(r.hi[k])));
    }
  }
}

TEST(IoRealMeshes, StanfordBunnyKeepsUnreferencedVertices) {
  if (!testing::mesh_exists("stanford-bunny.obj")) GTEST_SKIP();
  const IndexedMesh m = read_mesh(mesh_path("stanford-bunny.obj"));
  std::vector<bool> used(m.num_vertices(), false);
  for (std::uint32_t v : m.face_vertices) used[v] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 1113);
}

// ---- OBJ ------------------------------------------------------------------------------------

TEST(IoObj, AllFaceFormsRelativeIndicesCommentsAndCrlf) {
  const std::string obj =
      "# comment\r\nmtllib a.mtl\r\no thing\r\ng group\r\ns off\r\nusemtl m\r\n"
      "v 0 0 0\r\nv 1 0 0 # trailing comment\r\nv 1 1 0 1.0\r\nv 0 1 0 0.5 0.5 0.5\r\n"
      "vt 0 0\r\nvn 0 0 1\r\nvp 0.5\r\n"
      "f 1/1/1 2/1/1 3/1/1\r\nf 1//1 3//1 4//1\r\nf 1/1 2/1 3/1 4/1\r\nf -4 -3 -1\r\n"
      "f 1 2 \\\r\n 3\r\nl 1 2\r\n\r\n";
  const IndexedMesh m = read_string(obj, MeshFormat::kObj);
  ASSERT_EQ(m.num_vertices(), 4u);
  ASSERT_EQ(m.num_faces(), 5u);
  EXPECT_EQ(m.points[3], Vec3(0, 1, 0));
  const std::vector<std::uint32_t> expected = {0, 1, 2, 0, 2, 3, 0, 1, 2, 3, 0, 1, 3, 0, 1, 2};
  EXPECT_EQ(m.face_vertices, expected);
}

TEST(IoObj, ForwardReferencesAndNanAreAccepted) {
  const IndexedMesh m =
      read_string("f 1 2 3\nv nan 0 0\nv 1 +2 3e0\nv inf -inf 1e-5\n", MeshFormat::kObj);
  ASSERT_EQ(m.num_faces(), 1u);
  EXPECT_TRUE(std::isnan(m.points[0].x()));
  EXPECT_EQ(m.points[1], Vec3(1, 2, 3));
  EXPECT_TRUE(std::isinf(m.points[2].y()));
}

TEST(IoObj, MalformedInputsNameLineAndProblem) {
  const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  std::string e = read_error(v3 + "f 1 2 9\n", MeshFormat::kObj, "bad.obj");
  EXPECT_CONTAINS(e, "bad.obj");
  EXPECT_CONTAINS(e, "line 4");
  EXPECT_CONTAINS(e, "references vertex 9");
  EXPECT_CONTAINS(read_error(v3 + "f 1 -5 2\n", MeshFormat::kObj), "relative vertex index -5");
  EXPECT_CONTAINS(read_error(v3 + "f 0 1 2\n", MeshFormat::kObj), "index 0");
  EXPECT_CONTAINS(read_error(v3 + "f 1 2\n", MeshFormat::kObj), "at least 3");
  EXPECT_CONTAINS(read_error(v3 + "f 1 a 2\n", MeshFormat::kObj), "expected a vertex index");
  EXPECT_CONTAINS(read_error(v3 + "f 1 2x 3\n", MeshFormat::kObj), "'2x'");
  EXPECT_CONTAINS(read_error(v3 + "f 1 99999999999999999999 3\n", MeshFormat::kObj),
                  "vertex index");
  EXPECT_CONTAINS(read_error("v 1 2 x\n", MeshFormat::kObj), "expected a number");
  EXPECT_CONTAINS(read_error("v 1 2\n", MeshFormat::kObj), "expected 3 coordinates");
  EXPECT_CONTAINS(read_error("hello world\nthis is not a mesh\n", MeshFormat::kObj),
                  "no 'v' or 'f'");
  EXPECT_CONTAINS(read_error(v3, MeshFormat::kObj), "no faces");
  EXPECT_CONTAINS(read_error("", MeshFormat::kObj), "empty");
  EXPECT_CONTAINS(read_error(" \n\r\n", MeshFormat::kObj), "empty");
}

// ---- OFF ------------------------------------------------------------------------------------

TEST(IoOff, VariantsCommentsAndColours) {
  const IndexedMesh a = read_string(
      "# header comment\nCOFF\n\n4 2 0 # counts\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
      "1 1 0 0 0 255 255\n0 1 0 1 1 1 255\n3 0 1 2 255 0 0\n3 0 2 3\n",
      MeshFormat::kOff);
  ASSERT_EQ(a.num_faces(), 2u);
  EXPECT_EQ(a.points[2], Vec3(1, 1, 0));
  const IndexedMesh b =
      read_string("NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", MeshFormat::kOff);
  EXPECT_EQ(b.num_vertices(), 3u);
  const IndexedMesh c =
      read_string("4OFF\n3 1\n0 0 0 2\n2 0 0 2\n0 4 0 2\n3 0 1 2\n", MeshFormat::kOff);
  EXPECT_EQ(c.points[2], Vec3(0, 2, 0));
  const IndexedMesh d =
      read_string("OFF\r\n3 1 3\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n4 0 1 2 1\r\n", MeshFormat::kOff);
  EXPECT_EQ(d.face_degree(0), 4u);
}

TEST(IoOff, MalformedInputs) {
  std::string e =
      read_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", MeshFormat::kOff, "bad.off");
  EXPECT_CONTAINS(e, "bad.off, line 6");
  EXPECT_CONTAINS(e, "references vertex 3");
  EXPECT_CONTAINS(read_error("OFX\n3 1 0\n", MeshFormat::kOff), "OFF header");
  EXPECT_CONTAINS(read_error("OFF\nthree 1 0\n", MeshFormat::kOff), "vertex count");
  EXPECT_CONTAINS(read_error("OFF\n3 1 0\n0 0 0\n1 0 0\n", MeshFormat::kOff),
                  "unexpected end of file: expected vertex 2");
  EXPECT_CONTAINS(read_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", MeshFormat::kOff),
                  "expected face 0");
  EXPECT_CONTAINS(read_error("OFF\n3 1 0\n0 0 0\n1 0 z\n0 1 0\n3 0 1 2\n", MeshFormat::kOff),
                  "expected a number");
  EXPECT_CONTAINS(read_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", MeshFormat::kOff),
                  "vertex indices");
  EXPECT_CONTAINS(read_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", MeshFormat::kOff),
                  "at least 3");
  // Absurd counts fail when the data runs out, without allocating for them.
  EXPECT_CONTAINS(read_error("OFF\n2147483647 2147483647 0\n0 0 0\n", MeshFormat::kOff),
                  "unexpected end of file");
  EXPECT_CONTAINS(read_error("OFF\n99999999999 1 0\n", MeshFormat::kOff), "too large");
  EXPECT_CONTAINS(read_error("# only a comment\n", MeshFormat::kOff), "empty");
  EXPECT_CONTAINS(read_error("", MeshFormat::kOff), "empty");
}

std::string binary_off(bool big, bool colour_count) {
  Bytes b;
  b.big = big;
  b.text("OFF BINARY\n");
  b.put<std::int32_t>(4).put<std::int32_t>(2).put<std::int32_t>(0);
  const float xyz[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  for (float x : xyz) b.put(x);
  b.put<std::int32_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(2);
  if (colour_count) b.put<std::int32_t>(3).put(1.0f).put(0.0f).put(0.0f);
  b.put<std::int32_t>(4)
      .put<std::int32_t>(0)
      .put<std::int32_t>(1)
      .put<std::int32_t>(2)
      .put<std::int32_t>(3);
  if (colour_count) b.put<std::int32_t>(0);
  return b.s;
}

TEST(IoOff, BinaryLayouts) {
  for (bool big : {false, true})
    for (bool colours : {false, true}) {
      SCOPED_TRACE(std::to_string(big) + std::to_string(colours));
      const IndexedMesh m = read_string(binary_off(big, colours), MeshFormat::kOff);
      ASSERT_EQ(m.num_vertices(), 4u);
      ASSERT_EQ(m.num_faces(), 2u);
      EXPECT_EQ(m.points[2], Vec3(1, 1, 0));
      EXPECT_EQ(m.face_degree(1), 4u);
    }
}

TEST(IoOff, BinaryTruncatedAndAbsurd) {
  const std::string good = binary_off(false, false);
  std::string e = read_error(good.substr(0, good.size() - 3), MeshFormat::kOff, "t.off");
  EXPECT_CONTAINS(e, "t.off, byte offset");
  EXPECT_CONTAINS(e, "binary OFF");
  Bytes absurd;
  absurd.text("OFF BINARY\n").put<std::int32_t>(0x7fffffff).put<std::int32_t>(0x7fffffff);
  absurd.put<std::int32_t>(0).put(1.0f).put(2.0f).put(3.0f);
  e = read_error(absurd.s, MeshFormat::kOff);
  EXPECT_CONTAINS(e, "header claims 2147483647 vertices");
  EXPECT_CONTAINS(read_error("OFF BINARY\n\x01", MeshFormat::kOff), "unexpected end of file");

  Bytes bad_index;
  bad_index.text("OFF BINARY\n").put<std::int32_t>(3).put<std::int32_t>(1).put<std::int32_t>(0);
  for (int i = 0; i < 9; ++i) bad_index.put(0.5f);
  bad_index.put<std::int32_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(7);
  EXPECT_CONTAINS(read_error(bad_index.s, MeshFormat::kOff), "references vertex 7");

  if (testing::mesh_exists("amo.off")) {
    const std::string amo = file_bytes(mesh_path("amo.off"));
    for (std::size_t keep : {amo.size() - 1, amo.size() / 2, std::size_t{30}}) {
      e = read_error(amo.substr(0, keep), MeshFormat::kOff, "amo.off");
      EXPECT_CONTAINS(e, "amo.off, byte offset");
    }
  }
}

// ---- PLY ------------------------------------------------------------------------------------

TEST(IoPly, AsciiWithOtherElementsListsAndTypeAliases) {
  const std::string ply =
      "ply\r\nformat ascii 1.0\r\ncomment hi\r\nobj_info x\r\n"
      "element material 2\r\nproperty list uchar float shininess\r\nproperty uint8 id\r\n"
      "element vertex 4\r\nproperty float32 x\r\nproperty uchar red\r\nproperty double y\r\n"
      "property list int int junk\r\nproperty int16 z\r\n"
      "element face 2\r\nproperty uchar flags\r\nproperty list uint8 uint32 vertex_index\r\n"
      "property list uchar float texcoord\r\n"
      "end_header\r\n"
      "3 0.1 0.2 0.3 7\r\n0 8\r\n"
      "0 1 0 2 5 5 0\r\n1 2 0 0 1\r\n1 3 1 1 9 0\r\n0 4 1 0 0\r\n"
      "0 3 0 1 2 0\r\n1 3 0 2 3 2 0.5 0.5\r\n";
  const IndexedMesh m = read_string(ply, MeshFormat::kPly);
  ASSERT_EQ(m.num_vertices(), 4u);
  ASSERT_EQ(m.num_faces(), 2u);
  EXPECT_EQ(m.points[1], Vec3(1, 0, 1));
  EXPECT_EQ(m.points[2], Vec3(1, 1, 0));
  EXPECT_EQ(m.face_vertices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
}

// A binary PLY with unusual types: short list counts, uint16 indices, double/int coordinates.
std::string binary_ply(bool big, std::uint32_t nv_claimed = 3, int bad_index = -1) {
  Bytes b;
  b.big = big;
  b.text("ply\nformat ");
  b.text(big ? "binary_big_endian" : "binary_little_endian");
  b.text(" 1.0\nelement vertex " + std::to_string(nv_claimed) +
         "\nproperty double x\nproperty uchar alpha\nproperty float y\nproperty int z\n"
         "element edge 1\nproperty list uchar int vertex\nproperty short crease\n"
         "element face 1\nproperty list short ushort vertex_indices\nproperty float q\n"
         "end_header\n");
  for (int i = 0; i < 3; ++i) {
    b.put<double>(i == 1 ? 1.5 : 0.0).put<std::uint8_t>(200).put<float>(i == 2 ? 2.5f : 0.0f);
    b.put<std::int32_t>(i);
  }
  b.put<std::uint8_t>(2).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int16_t>(-3);
  b.put<std::int16_t>(3).put<std::uint16_t>(0).put<std::uint16_t>(1);
  b.put<std::uint16_t>(static_cast<std::uint16_t>(bad_index >= 0 ? bad_index : 2));
  b.put<float>(0.25f);
  return b.s;
}

TEST(IoPly, BinaryBothEndiannesses) {
  for (bool big : {false, true}) {
    const IndexedMesh m = read_string(binary_ply(big), MeshFormat::kPly);
    ASSERT_EQ(m.num_vertices(), 3u);
    ASSERT_EQ(m.num_faces(), 1u);
    EXPECT_EQ(m.points[1], Vec3(1.5, 0, 1));
    EXPECT_EQ(m.points[2], Vec3(0, 2.5, 2));
    EXPECT_EQ(m.face_vertices, (std::vector<std::uint32_t>{0, 1, 2}));
  }
}

TEST(IoPly, Tristrips) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
      "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 2 0\n6 0 1 2 3 -1 4\n";
  const IndexedMesh m = read_string(ply, MeshFormat::kPly);
  ASSERT_EQ(m.num_faces(), 2u);
  EXPECT_EQ(m.face_vertices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
}

TEST(IoPly, MalformedInputs) {
  std::string e = read_error(binary_ply(false, 3, 9), MeshFormat::kPly, "bad.ply");
  EXPECT_CONTAINS(e, "bad.ply, byte offset");
  EXPECT_CONTAINS(e, "references vertex 9");
  const std::string good = binary_ply(true);
  e = read_error(good.substr(0, good.size() - 5), MeshFormat::kPly);
  EXPECT_CONTAINS(e, "unexpected end of file");
  e = read_error(binary_ply(false, 0x80000000u), MeshFormat::kPly);
  EXPECT_CONTAINS(e, "header declares 2147483648 'vertex' elements");
  EXPECT_CONTAINS(read_error("ply\nformat foo 1.0\nend_header\n", MeshFormat::kPly), "format");
  EXPECT_CONTAINS(read_error("plx\nformat ascii 1.0\n", MeshFormat::kPly), "magic");
  EXPECT_CONTAINS(read_error("ply\nformat ascii 1.0\nelement vertex 1\n", MeshFormat::kPly),
                  "end_header");
  EXPECT_CONTAINS(read_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                             "property float y\nend_header\n0 0\n",
                             MeshFormat::kPly),
                  "no property 'z'");
  EXPECT_CONTAINS(
      read_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty quux x\n", MeshFormat::kPly),
      "unknown property type");
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  e = read_error(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", MeshFormat::kPly, "a.ply");
  EXPECT_CONTAINS(e, "a.ply, line 13");
  EXPECT_CONTAINS(e, "references vertex 5");
  EXPECT_CONTAINS(read_error(header + "0 0 0\n1 0 0\n0 x 0\n3 0 1 2\n", MeshFormat::kPly),
                  "expected a number");
  EXPECT_CONTAINS(read_error(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", MeshFormat::kPly),
                  "unexpected end of file");
  EXPECT_CONTAINS(read_error(header + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", MeshFormat::kPly),
                  "at least 3");
  EXPECT_CONTAINS(read_error("", MeshFormat::kPly), "empty");

  if (testing::mesh_exists("horse.ply")) {
    const std::string horse = file_bytes(mesh_path("horse.ply"));
    e = read_error(horse.substr(0, horse.size() / 2), MeshFormat::kPly, "horse.ply");
    EXPECT_CONTAINS(e, "'face' elements");
    e = read_error(horse.substr(0, horse.size() - 7), MeshFormat::kPly, "horse.ply");
    EXPECT_CONTAINS(e, "horse.ply, byte offset");
    EXPECT_CONTAINS(e, "unexpected end of file");
  }
}

// ---- STL ------------------------------------------------------------------------------------

std::string binary_stl(const std::string& header80, std::uint32_t claimed, int triangles) {
  Bytes b;
  std::string h = header80;
  h.resize(80, ' ');
  b.text(h).put<std::uint32_t>(claimed);
  const float corners[2][9] = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (int t = 0; t < triangles; ++t) {
    b.put(0.0f).put(0.0f).put(1.0f);
    for (float c : corners[t % 2]) b.put(c);
    b.put<std::uint16_t>(0);
  }
  return b.s;
}

TEST(IoStl, BinaryWeldsBitIdenticalCornersEvenWithSolidHeader) {
  for (const char* header : {"binary stl", "solid but actually binary"}) {
    const IndexedMesh m = read_string(binary_stl(header, 2, 2), MeshFormat::kStl);
    ASSERT_EQ(m.num_faces(), 2u);
    EXPECT_EQ(m.num_vertices(), 4u);
    EXPECT_EQ(m.face_vertices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2}));
  }
}

TEST(IoStl, AsciiSeveralSolidsMixedCaseAndWelding) {
  const std::string stl =
      "solid a\r\n facet normal 0 0 1\r\n  outer loop\r\n   vertex 0 0 0\r\n   vertex 1 0 0\r\n"
      "   vertex 0 1 0\r\n  endloop\r\n endfacet\r\nendsolid a\r\n"
      "SOLID B\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 1 0 0\nVERTEX 1 1 0\nVERTEX 0 1.0 0\n"
      "ENDLOOP\nENDFACET\nfacet normal 0 0 -1\nouter loop\nvertex -0 0 0\nvertex 0 1 0\n"
      "vertex 1 0 0\nendloop\nendfacet\nENDSOLID\n";
  const IndexedMesh m = read_string(stl, MeshFormat::kStl);
  ASSERT_EQ(m.num_faces(), 3u);
  EXPECT_EQ(m.num_vertices(), 5u);  // -0 is not bit-identical to 0
  EXPECT_EQ(m.face_vertices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 4, 2, 1}));
}

TEST(IoStl, MalformedInputs) {
  const std::string good = binary_stl("binary", 2, 2);
  std::string e = read_error(good.substr(0, good.size() - 1), MeshFormat::kStl, "t.stl");
  EXPECT_CONTAINS(e, "t.stl, byte offset 80");
  EXPECT_CONTAINS(e, "truncated");
  e = read_error(binary_stl("solid x", 2, 1), MeshFormat::kStl, "s.stl");
  EXPECT_CONTAINS(e, "binary STL");
  EXPECT_CONTAINS(e, "truncated");
  e = read_error(binary_stl("big", 0x80000000u, 1), MeshFormat::kStl);
  EXPECT_CONTAINS(e, "2147483648 triangles");
  EXPECT_CONTAINS(read_error(binary_stl("none", 0, 0), MeshFormat::kStl), "no faces");
  EXPECT_CONTAINS(read_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zz\n",
                             MeshFormat::kStl, "a.stl"),
                  "a.stl, line 4: expected a number for vertex z");
  EXPECT_CONTAINS(
      read_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", MeshFormat::kStl),
      "unexpected end of file");
  EXPECT_CONTAINS(read_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n"
                             "endfacet\nendsolid\n",
                             MeshFormat::kStl),
                  "expected 3");
  EXPECT_CONTAINS(read_error("hello", MeshFormat::kStl), "not an STL");
  EXPECT_CONTAINS(read_error("", MeshFormat::kStl), "empty");
  if (testing::mesh_exists("counter.unitsmm.STL")) {
    const std::string counter = file_bytes(mesh_path("counter.unitsmm.STL"));
    EXPECT_CONTAINS(read_error(counter.substr(0, counter.size() - 50), MeshFormat::kStl),
                    "truncated");
  }
}

TEST(IoRead, MshIsNotAnInputFormat) {
  EXPECT_CONTAINS(read_error("$MeshFormat\n4.1 0 8\n", MeshFormat::kMsh), "MSH");
}

// ---- garbage never crashes ------------------------------------------------------------------

// Mutated (flipped, truncated, spliced) valid files of every format: reading either succeeds
// with indices in range or throws dcquad::Error, nothing else.
TEST(IoFuzz, MutatedInputsThrowOnlyErrors) {
  struct Seed {
    std::string bytes;
    MeshFormat format;
  };
  const IndexedMesh small = make_cube(1);
  std::vector<Seed> seeds = {
      {write_string(small, MeshFormat::kObj), MeshFormat::kObj},
      {write_string(small, MeshFormat::kOff), MeshFormat::kOff},
      {write_string(small, MeshFormat::kPly), MeshFormat::kPly},
      {binary_off(false, true), MeshFormat::kOff},
      {binary_off(true, false), MeshFormat::kOff},
      {binary_ply(true), MeshFormat::kPly},
      {binary_stl("solid", 2, 2), MeshFormat::kStl},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       MeshFormat::kPly},
      {"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
       "endloop\nendfacet\nendsolid a\n",
       MeshFormat::kStl},
  };
  std::mt19937 rng(12345);
  int errors = 0, successes = 0;
  for (const Seed& seed : seeds) {
    for (int iteration = 0; iteration < 1500; ++iteration) {
      std::string bytes = seed.bytes;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < edits && !bytes.empty(); ++k) {
        const std::size_t at = rng() % bytes.size();
        switch (rng() % 5) {
          case 0: bytes[at] = static_cast<char>(rng()); break;
          case 1: bytes.resize(at); break;
          case 2: bytes.insert(at, 1, "0123456789-./ \n#e\xff"[rng() % 18]); break;
          case 3: bytes.erase(at, 1 + rng() % 8); break;
          case 4: bytes[at] = static_cast<char>(bytes[at] ^ (1 << (rng() % 8))); break;
        }
      }
      try {
        const IndexedMesh m = read_string(bytes, seed.format);
        for (std::uint32_t v : m.face_vertices) ASSERT_LT(v, m.num_vertices());
        ASSERT_EQ(m.face_offsets.back(), m.face_vertices.size());
        ++successes;
      } catch (const Error& e) {
        ASSERT_EQ(e.kind(), ErrorKind::kInvalidInput) << e.what();
        ++errors;
      }
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(successes, 0);
}

}  // namespace
}  // namespace dcquad
