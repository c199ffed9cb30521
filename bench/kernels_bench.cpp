// dcquad-kernels-bench — Google Benchmark micro-benchmarks of the hot kernels: Blossom-Quad
// matching, closest-point queries, segmentation. Speed figures live here, never in unit tests.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "core/geometry/triangle_bvh.h"
#include "core/mesh/mesh_types.h"
#include "core/quad/blossom_quad.h"
#include "segmentation/feature_segmentation.h"

namespace {

dcquad::IndexedMesh triangulated_grid(int n) {
  dcquad::IndexedMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.points.emplace_back(i, j, 0.05 * std::sin(0.3 * i) * std::cos(0.2 * j));
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

void BM_BlossomQuad(benchmark::State& state) {
  const dcquad::TriMesh mesh = dcquad::to_trimesh(triangulated_grid(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(dcquad::blossom_quad(mesh));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(mesh.n_faces()));
}
BENCHMARK(BM_BlossomQuad)->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_ClosestPoint(benchmark::State& state) {
  const dcquad::IndexedMesh mesh = triangulated_grid(static_cast<int>(state.range(0)));
  const dcquad::TriangleBVH bvh(mesh);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, static_cast<double>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(bvh.closest_point(dcquad::Vec3(u(rng), u(rng), 0.3)));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClosestPoint)->Arg(100)->Arg(1000);

void BM_SegmentByFeatures(benchmark::State& state) {
  const dcquad::TriMesh mesh = dcquad::to_trimesh(triangulated_grid(static_cast<int>(state.range(0))));
  dcquad::FeatureSegmentationOptions options;
  options.max_submesh_faces = 2000;
  for (auto _ : state) benchmark::DoNotOptimize(dcquad::segment_by_features(mesh, options));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(mesh.n_faces()));
}
BENCHMARK(BM_SegmentByFeatures)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
