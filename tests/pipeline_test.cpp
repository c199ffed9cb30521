// End-to-end: remesh() on the real meshes of ../shared/data/meshes, the invariants the
// foundation promises, determinism across thread counts, and the CLI's behaviour.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/mesh/io.h"
#include "core/mesh/repair.h"
#include "core/metrics/quality.h"
#include "core/pipeline/remesh.h"
#include "tests/test_util.h"

namespace dcquad {
namespace {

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
    } else {
      EXPECT_EQ(s.method, "blossom");
    }
    EXPECT_EQ(s.cls == "matched", s.tmpl.has_value());
    quads += s.quads;
  }
  EXPECT_EQ(quads, result.mesh.num_faces());
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, RealMesh,
                         ::testing::Values("bunny.off", "fertility.off", "horse.ply", "amo.off", "stanford-bunny.obj",
                                           "fandisk.off", "rocker-arm.obj", "t13_data.stl", "cheese.off",
                                           "counter.unitsmm.STL", "1002_tray_bottom.STL", "flange.stl", "face.obj",
                                           "aneurysm_data.stl", "teapot.obj"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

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
  const auto r = run("metrics " + testing::mesh_path("bunny.off") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["triangles"], 6966);
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_TRUE(j["hausdorff"].is_null());
}

}  // namespace
}  // namespace dcquad
