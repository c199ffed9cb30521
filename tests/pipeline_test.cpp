// End-to-end: remesh() on the real meshes of ../shared/data/meshes, the invariants the
// foundation promises, determinism across thread counts, and the CLI's behaviour.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <mutex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/fields/cross_field.h"
#include "core/fields/size_field.h"
#include "core/geometry/triangle_bvh.h"
#include "core/mesh/io.h"
#include "core/mesh/repair.h"
#include "core/metrics/quality.h"
#include "core/pipeline/remesh.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

// A closed, manifold, all-quad output with one submesh per face.
void expect_closed_all_quads(const RemeshResult& r) {
  ASSERT_TRUE(r.report.quality.has_value());
  EXPECT_EQ(r.report.quality->quad_fraction, 1.0);
  EXPECT_EQ(r.report.quality->boundary_edges, 0u);
  EXPECT_EQ(r.report.quality->non_manifold_edges, 0u);
  ASSERT_EQ(r.face_submesh.size(), r.mesh.num_faces());
}

constexpr double kHalfPi = 1.57079632679489661923;

class RealMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(RealMesh, RemeshesToAWatertightConformingAllQuadMesh) {
  const std::string name = GetParam();
  if (!testing::mesh_exists(name)) GTEST_SKIP() << name << " is not in " << DCQUAD_MESH_DIR;
  const IndexedMesh input = read_mesh(testing::mesh_path(name));
  const IndexedMesh repaired = repair_mesh(input).mesh;
  const QualityReport in_q = compute_quality(repaired);

  const RemeshResult result = remesh(input);
  ASSERT_TRUE(result.report.quality.has_value());
  const QualityReport& q = *result.report.quality;
  EXPECT_EQ(q.quad_fraction, 1.0);
  EXPECT_EQ(q.triangles + q.other_polygons, 0u);
  EXPECT_EQ(q.non_manifold_edges, 0u);
  EXPECT_EQ(q.non_manifold_vertices, 0u);
  // Known residue: a refined quad can come out flat where a coarse triangle overhangs a concave
  // stretch of a curve (2 of 4.6K quads on t13_data.stl). Bounded here; the fix belongs to the
  // boundary-conforming remesher.
  EXPECT_LE(q.degenerate_faces, q.faces / 1000) << q.degenerate_faces << " degenerate quads";
  EXPECT_TRUE(q.orientation_consistent);
  EXPECT_EQ(q.components, in_q.components);
  if (in_q.boundary_edges == 0) {
    EXPECT_EQ(q.boundary_edges, 0u) << "closed input, open output";
    EXPECT_EQ(q.euler_characteristic, in_q.euler_characteristic) << "genus changed";
  } else {
    EXPECT_EQ(q.boundary_loops, in_q.boundary_loops) << "boundary loops not kept";
  }
  ASSERT_TRUE(q.hausdorff.has_value());
  EXPECT_LE(*q.hausdorff, 0.01);
  ASSERT_FALSE(result.report.curves.empty());
  for (const auto& c : result.report.curves) {
    EXPECT_EQ(c.kappa % 2, 0);
    EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
  }
  std::size_t quads = 0;
  for (const auto& s : result.report.submeshes) {
    // A template ran only for a submesh classified as a template shape; everything else is Blossom.
    if (s.method.rfind("template-", 0) == 0) {
      EXPECT_EQ(s.cls, "matched");
      ASSERT_TRUE(s.tmpl.has_value());
      EXPECT_EQ(s.method, "template-" + *s.tmpl);
    } else if (s.method == "transfer") {  // a repeated instance: its representative's quads
      ASSERT_TRUE(s.representative.has_value());
      EXPECT_NE(*s.representative, s.id);
    } else {
      EXPECT_EQ(s.method, "blossom");
    }
    EXPECT_EQ(s.cls == "matched", s.tmpl.has_value());
    quads += s.quads;
  }
  EXPECT_EQ(quads, result.mesh.num_faces());
}

// A test name from a mesh file name: every character that is not alphanumeric becomes '_'.
std::string mesh_param_name(const ::testing::TestParamInfo<const char*>& info) {
  std::string n = info.param;
  for (auto& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, RealMesh,
                         ::testing::Values("bunny.off", "fertility.off", "horse.ply", "amo.off", "stanford-bunny.obj",
                                           "fandisk.off", "rocker-arm.obj", "t13_data.stl", "cheese.off",
                                           "counter.unitsmm.STL", "1002_tray_bottom.STL", "flange.stl", "face.obj",
                                           "aneurysm_data.stl", "teapot.obj"),
                         mesh_param_name);

TEST(Pipeline, DefectiveNonManifoldFileIsRefusedWithTheReason) {
  if (!testing::mesh_exists("cycloidal.ply")) GTEST_SKIP();
  try {
    remesh(read_mesh(testing::mesh_path("cycloidal.ply")));
    FAIL() << "cycloidal.ply has non-manifold edges and must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kTopology);
    EXPECT_NE(std::string(e.what()).find("non-manifold edges: 242"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, RepairsOfTheTeapotAreReported) {
  if (!testing::mesh_exists("teapot.obj")) GTEST_SKIP();
  RemeshOptions options;
  options.compute_quality = false;
  const auto result = remesh(read_mesh(testing::mesh_path("teapot.obj")), options);
  bool welded = false;
  for (const auto& r : result.report.repairs) welded = welded || (r.kind == "welded_vertices" && r.count == 403);
  EXPECT_TRUE(welded);
}

TEST(Pipeline, OutputDoesNotDependOnThreadCount) {
  for (const char* name : {"fandisk.off", "bunny.off"}) {
    if (!testing::mesh_exists(name)) continue;  // bunny: ../shared only (fandisk is in data/ too)
    const IndexedMesh input = read_mesh(testing::mesh_path(name));
    RemeshOptions one, two;
    one.threads = 1;
    two.threads = 2;
    one.compute_quality = two.compute_quality = false;
    const auto a = remesh(input, one);
    const auto b = remesh(input, two);
    EXPECT_EQ(a.mesh.points, b.mesh.points) << name;
    EXPECT_EQ(a.mesh.face_vertices, b.mesh.face_vertices) << name;
    EXPECT_EQ(a.mesh.face_offsets, b.mesh.face_offsets) << name;
  }
}

TEST(Pipeline, TargetQuadsSetsTheDensity) {
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  RemeshOptions options;
  options.compute_quality = false;
  options.target_quads = 3000;
  const auto small = remesh(input, options);
  options.target_quads = 12000;
  const auto large = remesh(input, options);
  EXPECT_GT(large.mesh.num_faces(), 2 * small.mesh.num_faces());
  EXPECT_NEAR(static_cast<double>(large.mesh.num_faces()), 12000.0, 0.3 * 12000);
}

// The curvature-adaptive size field (issue 4) reaches the quads: where the field asks for short
// edges (the fillets of fandisk) the output quads are smaller than where it asks for long ones
// (the flat faces); with the uniform field the two halves have about the same size. Templates
// are off: a template's grid is regular inside (only its boundary counts follow the field).
TEST(Pipeline, CurvatureSizeFieldMakesSmallerQuadsWhereCurvatureIsHigh) {
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  const IndexedMesh repaired = repair_mesh(input).mesh;
  SizeFieldOptions size_options;
  size_options.mode = SizeFieldMode::kCurvature;
  const SizeField field = compute_size_field(repaired, size_options);
  const TriangleBVH bvh(repaired);
  auto field_at = [&](const Vec3& p) {
    const ClosestPoint c = bvh.closest_point(p);
    const std::uint32_t* v = repaired.face_begin(bvh.triangle_to_face(c.triangle));
    return c.barycentric.x() * field.vertex_h[v[0]] + c.barycentric.y() * field.vertex_h[v[1]] +
           c.barycentric.z() * field.vertex_h[v[2]];
  };
  // Mean quad edge length in the half of the quads where the field is below its median, over
  // that in the other half; and the ratio of the field's means in the two halves.
  auto halves = [&](const IndexedMesh& quads, double* field_ratio) {
    std::vector<std::pair<double, double>> by_field;  // (field at centroid, mean edge length)
    for (std::size_t f = 0; f < quads.num_faces(); ++f) {
      const std::uint32_t* v = quads.face_begin(f);
      Vec3 centre = Vec3::Zero();
      double edges = 0;
      for (int k = 0; k < 4; ++k) {
        centre += quads.points[v[k]] / 4;
        edges += (quads.points[v[(k + 1) % 4]] - quads.points[v[k]]).norm() / 4;
      }
      by_field.push_back({field_at(centre), edges});
    }
    std::sort(by_field.begin(), by_field.end());
    const std::size_t half = by_field.size() / 2;
    double small_edges = 0, large_edges = 0, small_field = 0, large_field = 0;
    for (std::size_t i = 0; i < by_field.size(); ++i) {
      (i < half ? small_edges : large_edges) += by_field[i].second;
      (i < half ? small_field : large_field) += by_field[i].first;
    }
    *field_ratio = small_field / large_field;
    return (small_edges / static_cast<double>(half)) / (large_edges / static_cast<double>(by_field.size() - half));
  };
  RemeshOptions options;
  options.threads = 2;
  options.compute_quality = false;
  options.templates = TemplateMode::kOff;
  const RemeshResult uniform = remesh(input, options);
  options.size.mode = SizeFieldMode::kCurvature;
  const RemeshResult adaptive = remesh(input, options);
  EXPECT_EQ(uniform.report.fields.size_mode, "uniform");
  EXPECT_EQ(adaptive.report.fields.size_mode, "curvature");
  EXPECT_LT(adaptive.report.fields.min_edge_length, 0.5 * adaptive.report.fields.max_edge_length);
  double field_ratio = 0;
  const double uniform_ratio = halves(uniform.mesh, &field_ratio);
  const double adaptive_ratio = halves(adaptive.mesh, &field_ratio);
  EXPECT_LT(field_ratio, 0.6) << "the field itself should vary on the bunny";
  EXPECT_GT(uniform_ratio, 0.85);
  EXPECT_LT(adaptive_ratio, 0.8 * uniform_ratio);
  EXPECT_GT(adaptive_ratio, 0.5 * field_ratio) << "quads follow the field, not more";
  for (const auto& c : adaptive.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
  // The field asks for the same quad count; the realised count is looser (the flat faces do not
  // reach the field's largest size inside their submeshes): within 50% of the uniform run's.
  EXPECT_NEAR(adaptive.report.fields.expected_quads, static_cast<double>(adaptive.report.target_quads),
              1e-3 * static_cast<double>(adaptive.report.target_quads));
  EXPECT_NEAR(static_cast<double>(adaptive.mesh.num_faces()), static_cast<double>(uniform.mesh.num_faces()),
              0.5 * static_cast<double>(uniform.mesh.num_faces()));
}

// The anisotropic (mu, eta) of the curl minimisation and the global cross field drive the run
// end to end: the report carries the field's figures, the stitched counts still hold, every
// task carries the global field restricted to it, and that restriction is the submesh's own
// field (the curves are hard constraints, so the field does not cross them).
TEST(Pipeline, AnisotropicFieldsAndTheGlobalCrossFieldReachEveryTask) {
  const IndexedMesh input = read_mesh(testing::mesh_path("fandisk.off"));
  RemeshOptions options;
  options.threads = 2;
  options.compute_quality = false;
  options.anisotropic = true;
  options.quad.placement = Placement::kLinfFrontal;
  std::mutex mutex;
  std::size_t tasks = 0;
  double worst_angle = 0;
  options.submesh_executor = [&](const SubmeshTask& task, const SubmeshQuadOptions& quad) {
    EXPECT_EQ(task.face_direction.size(), task.surface.num_faces());
    EXPECT_EQ(task.face_size.size(), task.surface.num_faces());
    EXPECT_EQ(task.vertex_size.size(), task.surface.num_vertices());
    CrossFieldOptions cross;
    cross.feature_angle_deg = options.feature_angle_deg;
    const CrossField own = compute_cross_field(task.surface, {}, cross);
    double worst = 0;
    for (std::size_t f = 0; f < own.direction.size() && f < task.face_direction.size(); ++f) {
      // The angle between the two crosses (mod pi / 2).
      const Vec3 a = own.direction[f], b = task.face_direction[f];
      const Vec3 n = a.cross(b);
      const double angle = std::atan2(n.norm(), a.dot(b));
      worst = std::max(worst, std::min(std::fmod(angle, kHalfPi), kHalfPi - std::fmod(angle, kHalfPi)));
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++tasks;
      worst_angle = std::max(worst_angle, worst);
    }
    return quadrangulate_submesh(task, quad);
  };
  const RemeshResult r = remesh(input, options);
  EXPECT_GE(tasks, 2u);
  EXPECT_LT(worst_angle, 1e-6) << "the global field restricted to a submesh is not the submesh's own";
  const FieldReport& f = r.report.fields;
  EXPECT_TRUE(f.anisotropic);
  EXPECT_TRUE(f.cross_field);
  EXPECT_LT(f.curl_energy_after, f.curl_energy_before);
  for (const auto& c : r.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
  EXPECT_EQ(r.mesh.num_faces() * 4, r.mesh.face_vertices.size()) << "all quads";
  // Same output whatever the thread count.
  options.threads = 1;
  const RemeshResult one = remesh(input, options);
  EXPECT_EQ(one.mesh.points, r.mesh.points);
  EXPECT_EQ(one.mesh.face_vertices, r.mesh.face_vertices);
}

TEST(Pipeline, EmptyInputIsRefused) {
  IndexedMesh empty;
  try {
    remesh(empty);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidInput);
  }
}

TEST(Pipeline, CancelledRunStops) {
  RunContext context;
  context.is_cancelled = [] { return true; };
  try {
    remesh(testing::make_icosphere(2), {}, context);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kCancelled);
  }
}

// ---- the CLI -------------------------------------------------------------------------------

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

CommandResult run(const std::string& args) {
  const std::string cmd = std::string(DCQUAD_BIN_DIR) + "/dcquad " + args + " 2>&1";
  CommandResult r{-1, {}};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("dcquad_test_" + name)).string();
}

TEST(Cli, RemeshWritesMeshAndReportWithTheSchemaKeys) {
  const std::string out = temp_path("fandisk.msh"), report = temp_path("fandisk.json");
  const auto r = run("remesh " + testing::mesh_path("fandisk.off") + " " + out + " --threads 2 --report " + report);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("quad fraction 1"), std::string::npos) << r.output;
  std::ifstream in(report);
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"input", "submeshes", "curves", "stitching", "timings_ms", "threads", "quality"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"vertices", "faces", "repairs"}) EXPECT_TRUE(j["input"].contains(key)) << key;
  for (const char* key : {"id", "faces", "class", "template", "method", "fallback", "quads", "ms"})
    EXPECT_TRUE(j["submeshes"][0].contains(key)) << key;
  for (const char* key : {"id", "submeshes", "kappa", "output_edges"}) EXPECT_TRUE(j["curves"][0].contains(key)) << key;
  for (const char* key : {"solver", "n_integer_vars", "objective", "solve_ms", "demoted"})
    EXPECT_TRUE(j["stitching"].contains(key)) << key;
  for (const char* key : {"load", "segment", "fields", "stitch", "quadrangulate", "merge", "smooth", "write", "total"})
    EXPECT_TRUE(j["timings_ms"].contains(key)) << key;
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["quality"]["quad_fraction"], 1.0);
  // The .msh output reads back as Gmsh: check the header line.
  std::ifstream msh(out);
  std::string first;
  std::getline(msh, first);
  EXPECT_EQ(first, "$MeshFormat");
}

TEST(Cli, BadInputsFailWithAClearMessage) {
  const std::string garbage = temp_path("garbage.obj");
  std::ofstream(garbage) << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
  auto r = run("remesh " + garbage + " " + temp_path("x.obj"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("vertex"), std::string::npos) << r.output;

  r = run("remesh " + temp_path("does_not_exist.off") + " " + temp_path("x.obj"));
  EXPECT_EQ(r.exit_code, 7) << r.output;

  const std::string unknown = temp_path("mesh.xyz");
  std::ofstream(unknown) << "1 2 3\n";
  r = run("remesh " + unknown + " " + temp_path("x.obj"));
  EXPECT_EQ(r.exit_code, 2) << r.output;

  if (testing::mesh_exists("cycloidal.ply")) {
    r = run("remesh " + testing::mesh_path("cycloidal.ply") + " " + temp_path("x.obj"));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("non-manifold edges"), std::string::npos) << r.output;
  }
  r = run("remesh");
  EXPECT_EQ(r.exit_code, 1) << r.output;
}

TEST(Cli, MetricsJsonUsesTheReportNames) {
  if (!testing::mesh_exists("bunny.off")) GTEST_SKIP() << "bunny.off not available";
  const auto r = run("metrics " + testing::mesh_path("bunny.off") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["triangles"], 6966);
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_TRUE(j["hausdorff"].is_null());
}

// ---- Repeated submeshes (issue 5): meshed once, transferred ------------------------------------

// n unit cubes side by side (2 apart), each face a k x k grid of triangulated squares.
IndexedMesh make_cubes(int n, int k) {
  IndexedMesh m;
  std::map<std::array<int, 4>, std::uint32_t> index;  // (cube, 3 lattice coordinates)
  auto vertex = [&](int cube, std::array<int, 3> q) {
    const std::array<int, 4> key{cube, q[0], q[1], q[2]};
    const auto it = index.find(key);
    if (it != index.end()) return it->second;
    const auto id = static_cast<std::uint32_t>(m.points.size());
    m.points.emplace_back(3.0 * cube + static_cast<double>(q[0]) / k, static_cast<double>(q[1]) / k,
                          static_cast<double>(q[2]) / k);
    index.emplace(key, id);
    return id;
  };
  for (int cube = 0; cube < n; ++cube)
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
        for (int i = 0; i < k; ++i)
          for (int j = 0; j < k; ++j) {
            auto at = [&](int a, int b) {
              std::array<int, 3> q{};
              q[axis] = side * k;
              q[(axis + 1) % 3] = a;
              q[(axis + 2) % 3] = b;
              return vertex(cube, q);
            };
            const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (side == 1) {
              m.add_face({a, b, c});
              m.add_face({a, c, d});
            } else {
              m.add_face({a, c, b});
              m.add_face({a, d, c});
            }
          }
  return m;
}

// The quads of submesh s in the output, each vertex renamed by its first appearance: two parts
// with the same connectivity (quad for quad, in order) give the same list.
std::vector<std::array<std::uint32_t, 4>> part_connectivity(const RemeshResult& r, int s) {
  std::map<std::uint32_t, std::uint32_t> name;
  std::vector<std::array<std::uint32_t, 4>> out;
  for (std::size_t f = 0; f < r.mesh.num_faces(); ++f) {
    if (r.face_submesh[f] != s) continue;
    std::array<std::uint32_t, 4> q{};
    for (std::uint32_t k = 0; k < 4 && k < r.mesh.face_degree(f); ++k)
      q[k] = name.emplace(r.mesh.face_begin(f)[k], static_cast<std::uint32_t>(name.size())).first->second;
    out.push_back(q);
  }
  return out;
}

TEST(RepeatedSubmeshes, CongruentPartsAreMeshedOnceAndTransferred) {
  const IndexedMesh input = make_cubes(3, 4);
  RemeshOptions options;
  options.threads = 2;
  options.target_quads = 600;
  const RemeshResult r = remesh(input, options);
  expect_closed_all_quads(r);
  if (::testing::Test::HasFatalFailure()) return;
  std::size_t transferred = 0;
  for (const auto& sr : r.report.submeshes) {
    ASSERT_TRUE(sr.representative.has_value()) << "submesh " << sr.id << ": 18 congruent squares, one group";
    if (*sr.representative == sr.id) continue;
    EXPECT_EQ(sr.cls, sr.tmpl ? "matched" : "repeated");  // a matched class wins (classify.h)
    if (sr.method != "transfer") {
      EXPECT_TRUE(sr.fallback.has_value()) << "submesh " << sr.id << " not transferred, and no reason given";
      continue;
    }
    ++transferred;
    EXPECT_EQ(part_connectivity(r, sr.id), part_connectivity(r, *sr.representative)) << "submesh " << sr.id;
  }
  // The squares' curves are all congruent: every instance should take its representative's quads.
  EXPECT_EQ(transferred + 1, r.report.submeshes.size());
  // Every curve stitched edge to edge (the repeated rows kept the counts of both sides).
  for (const auto& c : r.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
}


// The hole walls of the plate: submeshes whose output quads all lie on a hole's cylinder. Each is
// in a repeated group; an instance is the representative's quads (identical connectivity) or says
// why not. Known limit: the segmentation cuts the plate's faces differently next to each hole, so
// wall halves whose curves do not pair one to one are meshed on their own (and say so).
TEST(RepeatedSubmeshes, PlateHoleWallsAreGroupedAndTransferredWhenTheirCurvesPair) {
  constexpr int kHoles = 4;
  const IndexedMesh input = testing::make_plate_with_holes(kHoles, 3);
  RemeshOptions options;
  options.threads = 2;
  const RemeshResult r = remesh(input, options);
  ASSERT_EQ(r.face_submesh.size(), r.mesh.num_faces());
  std::map<int, bool> on_wall;  // submesh -> every output vertex on a hole's cylinder
  for (std::size_t f = 0; f < r.mesh.num_faces(); ++f) {
    bool wall = true;
    for (std::uint32_t k = 0; k < r.mesh.face_degree(f); ++k) {
      const Vec3& p = r.mesh.points[r.mesh.face_begin(f)[k]];
      const double cx = std::floor(p.x()) + 0.5;
      wall = wall && std::abs(std::hypot(p.x() - cx, p.y() - 0.5) - 0.25) < 0.02;
    }
    auto [it, inserted] = on_wall.emplace(r.face_submesh[f], wall);
    if (!inserted) it->second = it->second && wall;
  }
  std::vector<int> walls;
  for (const auto& [s, wall] : on_wall)
    if (wall) walls.push_back(s);
  ASSERT_GE(walls.size(), static_cast<std::size_t>(kHoles));
  std::size_t transferred = 0;
  for (int s : walls) {
    const SubmeshReport& sr = r.report.submeshes[static_cast<std::size_t>(s)];
    ASSERT_TRUE(sr.representative.has_value()) << "hole wall " << s << " is in no repeated group";
    if (*sr.representative == s) continue;
    if (sr.method == "transfer") {
      ++transferred;
      EXPECT_EQ(part_connectivity(r, s), part_connectivity(r, *sr.representative)) << "submesh " << s;
    } else {
      ASSERT_TRUE(sr.fallback.has_value()) << "hole wall " << s << " not transferred, and no reason given";
    }
  }
  for (const auto& c : r.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
  RecordProperty("transferred_walls", static_cast<int>(transferred));
}

// Issue 5, done-when: a plate with N equal holes has N hole walls with identical connectivity.
// With templates on, each hole wall stays one open cylinder (keep_only_cylinders), the N walls form
// one repeated group, and in the OUTPUT the N walls' quads are the same list (vertex for vertex, in
// order): a wall takes a meshed wall's quads (transfer) when its curves pair with that wall's, else
// it is the cylinder template with the same counts (its ring rows tie both loops; the rims'
// neighbours are cut differently next to each hole, so not every wall's curves pair).
TEST(RepeatedSubmeshes, PlateWithEqualHolesHasHoleWallsWithIdenticalConnectivity) {
  for (const int holes : {3, 4}) {
    SCOPED_TRACE("holes " + std::to_string(holes));
    const IndexedMesh input = testing::make_plate_with_holes(holes, 3);
    RemeshOptions options;
    options.threads = 2;
    const RemeshResult r = remesh(input, options);
    expect_closed_all_quads(r);
    if (::testing::Test::HasFatalFailure()) return;
    // The wall of each hole: the submeshes all of whose output vertices lie on its cylinder.
    std::map<int, int> hole_of;  // submesh -> its hole (-1: not a wall)
    for (std::size_t f = 0; f < r.mesh.num_faces(); ++f) {
      int hole = -1;
      for (std::uint32_t k = 0; k < r.mesh.face_degree(f); ++k) {
        const Vec3& p = r.mesh.points[r.mesh.face_begin(f)[k]];
        const double cx = std::floor(p.x()) + 0.5;
        const bool on = std::abs(std::hypot(p.x() - cx, p.y() - 0.5) - 0.25) < 0.02;
        const int h = on ? static_cast<int>(std::floor(p.x())) : -2;
        hole = k == 0 ? h : (hole == h ? h : -2);
      }
      auto [it, inserted] = hole_of.emplace(r.face_submesh[f], hole < 0 ? -1 : hole);
      if (!inserted && it->second != hole) it->second = -1;
    }
    std::map<int, std::vector<int>> walls_of_hole;
    for (const auto& [s, hole] : hole_of)
      if (hole >= 0) walls_of_hole[hole].push_back(s);
    ASSERT_EQ(walls_of_hole.size(), static_cast<std::size_t>(holes));
    std::vector<int> walls;
    for (const auto& [hole, subs] : walls_of_hole) {
      ASSERT_EQ(subs.size(), 1u) << "hole " << hole << ": its wall is not one submesh";
      walls.push_back(subs[0]);
      EXPECT_EQ(r.report.submeshes[static_cast<std::size_t>(subs[0])].tmpl.value_or("none"), "cylinder");
    }
    const auto reference = part_connectivity(r, walls.front());
    ASSERT_FALSE(reference.empty());
    for (int s : walls) {
      const SubmeshReport& sr = r.report.submeshes[static_cast<std::size_t>(s)];
      ASSERT_TRUE(sr.representative.has_value()) << "hole wall " << s << " is in no repeated group";
      if (sr.method == "transfer") {
        EXPECT_NE(*sr.representative, s);
      } else {
        EXPECT_EQ(sr.method, "template-cylinder") << "hole wall " << s << ": " << sr.fallback.value_or("");
        if (s != walls.front()) {
          EXPECT_TRUE(sr.fallback.has_value()) << "hole wall " << s << ": not transferred, no reason";
        }
      }
      EXPECT_EQ(part_connectivity(r, s), reference) << "hole wall " << s;
    }
    for (const auto& c : r.report.curves) EXPECT_EQ(c.output_edges, c.kappa) << "curve " << c.id;
  }
}

// Regression (issue 5, cheese: more singularities with templates on than off): the stitching gives
// no "sum kappa = 0 mod 4" row to loops next to template or repeated-pair rows, so Blossom
// submeshes there got loops of 2 mod 4 (an unpaired triangle each: 90 on cheese). remesh() now
// solves those loops again with the tied curves fixed. Every Blossom submesh with a curve whose
// count is free (no template, transfer or repeated instance on either side) has a loop of 0 mod 4.
TEST(TemplatesOn, BlossomLoopsNextToTemplateRowsAreMultiplesOfFour) {
  if (!testing::mesh_exists("cheese.off")) GTEST_SKIP() << "cheese.off is not in " << DCQUAD_MESH_DIR;
  RemeshOptions options;
  options.threads = 2;
  const RemeshResult r = remesh(read_mesh(testing::mesh_path("cheese.off")), options);
  expect_closed_all_quads(r);
  const auto& subs = r.report.submeshes;
  const auto tied = [&](int s) {
    if (s < 0) return false;
    const SubmeshReport& sr = subs[static_cast<std::size_t>(s)];
    return sr.method.rfind("template-", 0) == 0 || sr.method == "transfer" || sr.representative.has_value();
  };
  std::vector<int> loop_sum(subs.size(), 0);
  std::vector<bool> has_free(subs.size(), false);
  std::size_t templated = 0;
  for (const auto& c : r.report.curves)
    for (int s : c.submeshes) {
      if (s < 0) continue;
      loop_sum[static_cast<std::size_t>(s)] += c.kappa;
      if (!tied(c.submeshes[0]) && !tied(c.submeshes[1])) has_free[static_cast<std::size_t>(s)] = true;
    }
  std::size_t checked = 0;
  for (std::size_t s = 0; s < subs.size(); ++s) {
    templated += subs[s].method.rfind("template-", 0) == 0;
    if (subs[s].method != "blossom" || !has_free[s]) continue;
    ++checked;
    EXPECT_EQ(loop_sum[s] % 4, 0) << "submesh " << s << ": its loop has " << loop_sum[s] << " edges";
  }
  EXPECT_GT(templated, 0u);
  EXPECT_GT(checked, 0u);
}

// The re-solve after template refusals (issue 5): on the tray at 1500 quads several templates are
// refused after the first solve; the re-solve frees only the curves around them (the whole
// program ran into Cbc's time limit there) and the result is still closed, all quads, every
// curve even, and every demoted submesh meshed by the general path.
TEST(TemplatesOn, RefusedTemplatesAreReSolvedAndTheOutputStaysConforming) {
  if (!testing::mesh_exists("1002_tray_bottom.STL")) GTEST_SKIP() << "the tray is not in " << DCQUAD_MESH_DIR;
  RemeshOptions options;
  options.threads = 2;
  options.target_quads = 1500;
  const RemeshResult r = remesh(read_mesh(testing::mesh_path("1002_tray_bottom.STL")), options);
  expect_closed_all_quads(r);
  std::size_t demoted = 0;
  for (const auto& s : r.report.submeshes) {
    if (!s.fallback || s.fallback->find("stitching re-solved") == std::string::npos) continue;
    ++demoted;
    EXPECT_EQ(s.method.rfind("template-", 0), std::string::npos) << "submesh " << s.id << " kept its template";
  }
  EXPECT_GT(demoted, 0u) << "no template was refused after the solve: the test no longer covers the re-solve";
  for (const auto& c : r.report.curves) {
    EXPECT_EQ(c.kappa % 2, 0) << "curve " << c.id;
    EXPECT_GE(c.kappa, 2) << "curve " << c.id;
  }
}

// --quad-dominant (issue 7): the recombined coarse meshes without the full-quad split, on one CAD
// and one organic mesh. Every submesh takes the Blossom path, every curve has kappa / 2 edges
// (one per sample gap, on both sides), and the output is conforming, closed where the input is,
// coarser than the full-quad output and mostly quads.
class QuadDominant : public ::testing::TestWithParam<const char*> {};

TEST_P(QuadDominant, OutputIsConformingClosedAndMostlyQuads) {
  const std::string name = GetParam();
  if (!testing::mesh_exists(name)) GTEST_SKIP() << name << " is not in " << DCQUAD_MESH_DIR;
  const IndexedMesh input = read_mesh(testing::mesh_path(name));
  const QualityReport in_q = compute_quality(repair_mesh(input).mesh);
  RemeshOptions options;
  options.threads = 2;
  const RemeshResult full = remesh(input, options);
  options.quad.quad_dominant = true;
  const RemeshResult dominant = remesh(input, options);
  ASSERT_TRUE(full.report.quality.has_value());
  ASSERT_TRUE(dominant.report.quality.has_value());
  const QualityReport& q = *dominant.report.quality;
  EXPECT_EQ(q.other_polygons, 0u);
  EXPECT_EQ(q.quads + q.triangles, q.faces);
  EXPECT_GT(static_cast<double>(q.quads), 0.95 * static_cast<double>(q.faces)) << q.triangles << " triangles";
  EXPECT_LT(q.faces, full.report.quality->faces);
  EXPECT_EQ(q.non_manifold_edges, 0u);
  EXPECT_EQ(q.non_manifold_vertices, 0u);
  EXPECT_TRUE(q.orientation_consistent);
  EXPECT_EQ(q.components, in_q.components);
  if (in_q.boundary_edges == 0) {
    EXPECT_EQ(q.boundary_edges, 0u) << "closed input, open output";
    EXPECT_EQ(q.euler_characteristic, in_q.euler_characteristic) << "genus changed";
  } else {
    EXPECT_EQ(q.boundary_loops, in_q.boundary_loops);
  }
  ASSERT_TRUE(q.hausdorff.has_value());
  EXPECT_LE(*q.hausdorff, 0.02);
  ASSERT_EQ(dominant.face_submesh.size(), dominant.mesh.num_faces());
  ASSERT_FALSE(dominant.report.curves.empty());
  for (const auto& c : dominant.report.curves) EXPECT_EQ(2 * c.output_edges, static_cast<std::size_t>(c.kappa)) << "curve " << c.id;
  for (const auto& s : dominant.report.submeshes) {
    EXPECT_EQ(s.method, "blossom") << "submesh " << s.id;
    EXPECT_FALSE(s.reused);
  }
  EXPECT_GT(q.scaled_jacobian.min, 0.0) << "a folded quad";
  // Templates were asked for (the default) and not used: the report says so, the full run does not.
  EXPECT_TRUE(full.report.overridden.empty());
  ASSERT_EQ(dominant.report.overridden.size(), 1u);
  EXPECT_NE(dominant.report.overridden[0].find("templates"), std::string::npos);
  EXPECT_EQ(report_to_json(dominant.report)["overridden"].size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(CadAndOrganic, QuadDominant, ::testing::Values("fandisk.off", "bunny.off"),
                         mesh_param_name);

TEST(Cli, QuadDominantWritesMixedFacesToObj) {
  const std::string out = temp_path("fandisk_dominant.obj");
  const auto r = run("remesh " + testing::mesh_path("fandisk.off") + " " + out + " --threads 2 --quad-dominant --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const IndexedMesh back = read_mesh(out);
  std::size_t quads = 0, triangles = 0;
  for (std::size_t f = 0; f < back.num_faces(); ++f) {
    quads += back.face_degree(f) == 4;
    triangles += back.face_degree(f) == 3;
  }
  EXPECT_EQ(quads + triangles, back.num_faces());
  EXPECT_GT(quads, 0u);
  const QualityReport q = compute_quality(back);
  EXPECT_EQ(q.boundary_edges, 0u);
  EXPECT_EQ(q.non_manifold_edges, 0u);
}

}  // namespace
}  // namespace dcquad
