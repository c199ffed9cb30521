// The greedy hexahedron selection (core/hex/recombine.h, select_compatible) checked against the
// exact maximum-weight compatible set (core/hex/recombine_exact.h, Cbc) on small cases (issue 11).
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <random>

#include "core/hex/hex_mesh.h"
#include "core/hex/recombine.h"
#include "core/hex/recombine_exact.h"
#include "core/hex/tetrahedralize.h"
#include "core/mesh/io.h"

namespace dcquad {
namespace {

ElementCandidate fake(std::vector<std::uint32_t> tets, std::vector<std::pair<TriangleKey, FaceKey>> boundary = {}) {
  ElementCandidate c;
  c.element.type = ElementType::kHexahedron;
  c.tets = std::move(tets);
  c.boundary = std::move(boundary);
  return c;
}

double weight_of(const std::vector<double>& w, const std::vector<std::size_t>& s) {
  double sum = 0;
  for (std::size_t i : s) sum += w[i];
  return sum;
}

// The two rules, as pairs: a shared tetrahedron; one triangle on two different faces. A matched
// quad (the same face on both sides of the triangle) is no conflict.
TEST(ExactRecombine, ConflictsAreTheGreedyPassRules) {
  const TriangleKey t012{0, 1, 2};
  const FaceKey q0123{0, 1, 2, 3}, q0124{0, 1, 2, 4};
  std::vector<ElementCandidate> c;
  c.push_back(fake({0, 1}, {{t012, q0123}}));
  c.push_back(fake({1, 2}));                  // shares tet 1 with 0
  c.push_back(fake({3}, {{t012, q0124}}));    // another quad on triangle 012: conflicts with 0 and 4
  c.push_back(fake({5}, {{t012, q0123}}));    // the same quad as 0: matched, no conflict
  c.push_back(fake({6}, {{t012, q0123}}));    // the same quad as 0 and 3
  const auto pairs = candidate_conflicts(c);
  const std::vector<std::pair<std::size_t, std::size_t>> expected = {{0, 1}, {0, 2}, {2, 3}, {2, 4}};
  EXPECT_EQ(pairs, expected);
  EXPECT_TRUE(selection_is_compatible(c, {0, 3}));
  EXPECT_FALSE(selection_is_compatible(c, {0, 1}));
  EXPECT_FALSE(selection_is_compatible(c, {2, 4}));
}

// Greedy in rank order takes the heavy candidate first and blocks two lighter ones whose sum is
// larger: the exact solve finds them, and it never does worse than its incumbent.
TEST(ExactRecombine, FindsWhatTheGreedyPassMisses) {
  std::vector<ElementCandidate> c;
  c.push_back(fake({0, 1}));
  c.push_back(fake({0}));
  c.push_back(fake({1}));
  c.push_back(fake({2}));
  const std::vector<double> w = {1.0, 0.6, 0.6, 0.5};
  std::vector<char> used(3, 0);
  FaceRegistry faces;
  const auto greedy = select_compatible(c, used, faces);
  EXPECT_EQ(greedy, (std::vector<std::size_t>{0, 3}));
  const ExactSelection exact = select_compatible_exact(c, w, 10, greedy);
  EXPECT_TRUE(exact.proven_optimal);
  EXPECT_EQ(exact.selected, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_NEAR(exact.objective, 1.7, 1e-12);
  EXPECT_THROW(select_compatible_exact(c, {1.0}), Error);
  EXPECT_THROW(select_compatible_exact(c, {1.0, -1.0, 0.0, 0.0}), Error);
}

// A lattice of n^3 points in a box, each moved by up to `jitter` x h (fixed seed), and its
// Delaunay tetrahedra: many overlapping hexahedron candidates, as in the mesher's interior.
struct SmallCase {
  std::vector<Vec3> points;
  std::vector<Tetrahedron> tets;
};
SmallCase jittered_lattice(int n, double jitter, std::uint32_t seed) {
  SmallCase s;
  std::mt19937 rng(seed);
  const auto uniform = [&] { return (static_cast<double>(rng()) / 4294967295.0) * 2 - 1; };  // [-1, 1]
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Vec3 p(i, j, k);
        if (i > 0 && i < n - 1 && j > 0 && j < n - 1 && k > 0 && k < n - 1)
          p += jitter * Vec3(uniform(), uniform(), uniform());
        s.points.push_back(p);
      }
  for (const auto& t : delaunay_tetrahedra(s.points, [](const Vec3&) { return true; })) s.tets.push_back(t);
  return s;
}

double candidate_volume(const SmallCase& s, const ElementCandidate& c) {
  double v = 0;
  for (std::uint32_t t : c.tets) {
    const auto& q = s.tets[t];
    const auto& p = s.points;
    v += (p[q[1]] - p[q[0]]).cross(p[q[2]] - p[q[0]]).dot(p[q[3]] - p[q[0]]) / 6;
  }
  return v;
}

// The check the issue asks for: on small cases the greedy pass is compared with the exact optimum
// of the hexahedra's volume. The exact value bounds the greedy one (a failure here is a bug in one
// of them); the ratio is printed, and the greedy pass must keep at least 90 % of the optimum.
TEST(ExactRecombine, GreedyIsCloseToTheExactOptimumOnSmallLattices) {
  struct Row {
    int n;
    double jitter;
    std::uint32_t seed;
  };
  double worst = 1;
  for (const Row& row : {Row{5, 0.0, 1}, Row{5, 0.15, 1}, Row{6, 0.2, 2}, Row{6, 0.25, 3}, Row{7, 0.2, 4}, Row{10, 0.1, 5}, Row{10, 0.2, 6}, Row{12, 0.15, 7}}) {
    const SmallCase s = jittered_lattice(row.n, row.jitter, row.seed);
    const auto hexes = enumerate_hexahedra(s.points, s.tets, 0.3);
    ASSERT_FALSE(hexes.empty());
    std::vector<double> w;
    for (const auto& c : hexes) w.push_back(candidate_volume(s, c));
    std::vector<char> used(s.tets.size(), 0);
    FaceRegistry faces;
    const auto greedy = select_compatible(hexes, used, faces);
    ASSERT_TRUE(selection_is_compatible(hexes, greedy));
    const ExactSelection exact = select_compatible_exact(hexes, w, 60);
    ASSERT_TRUE(exact.proven_optimal) << exact.status;
    ASSERT_TRUE(selection_is_compatible(hexes, exact.selected));
    const double g = weight_of(w, greedy);
    EXPECT_GE(exact.objective, g - 1e-9);
    const double box = (row.n - 1.0) * (row.n - 1.0) * (row.n - 1.0);
    std::cout << "lattice n=" << row.n << " jitter " << row.jitter << ": " << hexes.size() << " candidates, "
              << exact.conflict_rows << " rows; hex volume greedy " << g / box * 100 << " %, exact "
              << exact.objective / box * 100 << " % (" << exact.ms << " ms); greedy/exact " << g / exact.objective
              << "\n";
    if (row.jitter == 0) {
      EXPECT_NEAR(g, box, 1e-9) << "an unjittered lattice is all hexahedra";
    }
    worst = std::min(worst, g / exact.objective);
  }
  EXPECT_GE(worst, 0.9);
}

// The mesher with the exact selection on a small CAD case (fandisk at h = 0.15, diagonal / 50:
// ~46K tetrahedra, ~4.4K hexahedron candidates; Cbc proves it in ~20 s): at least the greedy
// pass's hex volume (Cbc starts from it), no inverted element, the same enclosed volume.
TEST(ExactRecombine, MesherWithExactSelectionOnACoarseCadPart) {
  const IndexedMesh mesh = read_mesh(std::string(DCQUAD_MESH_DIR) + "/fandisk.off");
  HexMeshOptions options;
  options.size = 0.15;
  options.recombine.threads = 1;
  options.recombine.exact_time_limit_s = 60;
  const HexMeshResult greedy = hex_dominant_mesh(mesh, options);
  options.recombine.hex_selection = HexSelection::kExact;
  const HexMeshResult exact = hex_dominant_mesh(mesh, options);
  const auto hex = static_cast<std::size_t>(ElementType::kHexahedron);
  EXPECT_EQ(exact.inverted.count, 0u);
  EXPECT_LT(exact.volume_error, 1e-3);
  EXPECT_GE(exact.by_type[hex].volume, greedy.by_type[hex].volume - 1e-9 * greedy.meshed_volume);
  EXPECT_LE(exact.by_type[hex].volume, exact.hex_volume_bound * (1 + 1e-9));
  const auto report = hex_mesh_report_json(exact);
  EXPECT_EQ(report["hex_selection"]["method"], "exact");
  EXPECT_EQ(report["hex_selection"]["proven_optimal"].get<bool>(), exact.hex_selection_optimal);
  EXPECT_EQ(hex_mesh_report_json(greedy)["hex_selection"]["method"], "greedy");
  std::cout << "fandisk h=0.15: " << greedy.hex_candidates << " hex candidates; hex volume greedy "
            << greedy.by_type[hex].volume / greedy.meshed_volume * 100 << " %, exact "
            << exact.by_type[hex].volume / exact.meshed_volume * 100 << " %"
            << (exact.hex_selection_optimal ? " (proven optimal)" : " (Cbc's time limit)") << "\n";
}

}  // namespace
}  // namespace dcquad
