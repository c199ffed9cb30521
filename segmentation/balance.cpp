#include "segmentation/balance.h"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "segmentation/feature_segmentation.h"
#include "segmentation/label_ops.h"

namespace dcquad {
namespace {

void validate(const BalanceOptions& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorKind::kInvalidInput, "balance: " + what); };
  if (o.max_faces < 1) bad("max_faces must be >= 1");
  if (o.max_area && !(*o.max_area > 0)) bad("max_area must be > 0");
  if (!(o.imbalance >= 0.001 && o.imbalance <= 1)) bad("imbalance must be in [0.001, 1]");
}

// Splits one connected submesh (faces ascending) into k parts with METIS; returns the part of
// each face, in the order of `faces`.
std::vector<idx_t> metis_parts(const TriMesh& mesh, const std::vector<std::uint32_t>& faces,
                               const std::vector<double>& face_area, bool by_area, std::size_t k,
                               const BalanceOptions& options, std::vector<int>& local) {
  const auto n = static_cast<idx_t>(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) local[faces[i]] = static_cast<int>(i);
  std::vector<idx_t> xadj(faces.size() + 1, 0), adjncy;
  adjncy.reserve(faces.size() * 3);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    for (auto g : mesh.ff_range(mesh.face_handle(static_cast<int>(faces[i]))))
      if (local[g.idx()] >= 0) adjncy.push_back(local[g.idx()]);
    xadj[i + 1] = static_cast<idx_t>(adjncy.size());
  }
  idx_t ncon = by_area ? 2 : 1;
  std::vector<idx_t> vwgt;
  if (by_area) {
    double total = 0;
    for (auto f : faces) total += face_area[f];
    vwgt.reserve(faces.size() * 2);
    for (auto f : faces) {
      vwgt.push_back(1);
      const double w = total > 0 ? face_area[f] / total * 1e7 : 1.0;
      vwgt.push_back(std::max<idx_t>(1, static_cast<idx_t>(std::llround(w))));
    }
  }
  std::vector<real_t> ubvec(static_cast<std::size_t>(ncon), static_cast<real_t>(1 + options.imbalance));
  idx_t metis_options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(metis_options);
  metis_options[METIS_OPTION_SEED] = options.seed;
  metis_options[METIS_OPTION_CONTIG] = 1;
  metis_options[METIS_OPTION_NUMBERING] = 0;
  idx_t nparts = static_cast<idx_t>(k);
  idx_t objval = 0;
  std::vector<idx_t> part(faces.size(), 0);
  idx_t nv = n;
  const int status = METIS_PartGraphKway(&nv, &ncon, xadj.data(), adjncy.data(), by_area ? vwgt.data() : nullptr,
                                         nullptr, nullptr, &nparts, nullptr, ubvec.data(), metis_options, &objval,
                                         part.data());
  for (auto f : faces) local[f] = -1;
  if (status != METIS_OK)
    throw Error(ErrorKind::kSolver, "balance: METIS_PartGraphKway failed with status " + std::to_string(status));
  return part;
}

}  // namespace

const char* balance_splitter_name(BalanceSplitter splitter) {
  return splitter == BalanceSplitter::kMetis ? "metis" : "geodesic";
}

BalanceResult balance_submeshes(const TriMesh& mesh, const std::vector<int>& face_label,
                                const BalanceOptions& options, const RunContext& context) {
  validate(options);
  const LabelRegions regions = connected_regions(mesh, face_label);
  BalanceResult result;
  result.splitter = options.splitter;

  std::vector<double> face_area(mesh.n_faces());
  for (auto f : mesh.faces()) face_area[f.idx()] = mesh.calc_face_area(f);
  std::vector<std::vector<std::uint32_t>> faces(static_cast<std::size_t>(regions.count));
  for (std::size_t f = 0; f < regions.face_label.size(); ++f)
    faces[regions.face_label[f]].push_back(static_cast<std::uint32_t>(f));

  FeatureSegmentationOptions caps;
  caps.max_submesh_faces = options.max_faces;
  caps.max_submesh_area = options.max_area;
  caps.keep_cylinders = options.keep_cylinders;

  std::vector<int> labels = regions.face_label;
  int next = regions.count;
  std::vector<int> local(mesh.n_faces(), -1);
  for (const auto& region : faces) {
    double area = 0;
    for (auto f : region) area += face_area[f];
    const bool over_faces = region.size() > options.max_faces;
    const bool over_area = options.max_area && area > *options.max_area;
    if (!over_faces && !over_area) continue;
    ++result.oversized;
    if (options.splitter != BalanceSplitter::kMetis) continue;
    context.throw_if_cancelled();
    // The fewest parts whose mean, with the allowed imbalance, stays within every cap.
    const double slack = 1 + options.imbalance;
    std::size_t k = static_cast<std::size_t>(
        std::ceil(static_cast<double>(region.size()) * slack / static_cast<double>(options.max_faces)));
    if (options.max_area) k = std::max(k, static_cast<std::size_t>(std::ceil(area * slack / *options.max_area)));
    k = std::min(std::max<std::size_t>(k, 2), region.size());
    if (k < 2) continue;
    const std::vector<idx_t> part = metis_parts(mesh, region, face_area, options.max_area.has_value(), k, options, local);
    const int base = labels[region.front()];
    std::vector<int> part_label(k, -1);
    part_label[0] = base;
    for (std::size_t i = 0; i < region.size(); ++i) {
      const auto p = static_cast<std::size_t>(part[i]);
      if (part_label[p] < 0) part_label[p] = next++;
      labels[region[i]] = part_label[p];
    }
    for (std::size_t p = 1; p < k; ++p)
      if (part_label[p] >= 0) ++result.added_parts;
  }

  // Discs within the caps (for kGeodesic this is the whole split).
  SegmentationResult discs = split_into_bounded_discs(mesh, std::move(labels), caps, context);
  if (options.splitter == BalanceSplitter::kMetis)
    result.disc_bisections = discs.bisections;
  else
    result.added_parts = discs.bisections;
  result.face_label = std::move(discs.face_label);
  result.submesh_count = discs.submesh_count;
  return result;
}

}  // namespace dcquad
