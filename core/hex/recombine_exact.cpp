#include "core/hex/recombine_exact.h"

#include <CbcModel.hpp>
#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <utility>

#include "core/error.h"

namespace dcquad {
namespace {

bool share_a_tet(const ElementCandidate& a, const ElementCandidate& b) {
  auto i = a.tets.begin(), j = b.tets.begin();
  while (i != a.tets.end() && j != b.tets.end()) {
    if (*i == *j) return true;
    if (*i < *j)
      ++i;
    else
      ++j;
  }
  return false;
}

// Tetrahedron -> candidates holding it, for tetrahedra in at least two candidates.
std::map<std::uint32_t, std::vector<std::size_t>> tet_cliques(const std::vector<ElementCandidate>& c) {
  std::map<std::uint32_t, std::vector<std::size_t>> by_tet;
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::uint32_t t : c[i].tets) by_tet[t].push_back(i);
  for (auto it = by_tet.begin(); it != by_tet.end();)
    it = it->second.size() < 2 ? by_tet.erase(it) : std::next(it);
  return by_tet;
}

// Pairs sharing a boundary triangle on different faces and no tetrahedron (rule 2 alone).
std::vector<std::pair<std::size_t, std::size_t>> face_conflicts(const std::vector<ElementCandidate>& c) {
  std::map<TriangleKey, std::vector<std::pair<std::size_t, FaceKey>>> by_triangle;
  for (std::size_t i = 0; i < c.size(); ++i)
    for (const auto& [tri, face] : c[i].boundary) by_triangle[tri].emplace_back(i, face);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [tri, holders] : by_triangle)
    for (std::size_t x = 0; x < holders.size(); ++x)
      for (std::size_t y = x + 1; y < holders.size(); ++y) {
        const auto [a, fa] = holders[x];
        const auto [b, fb] = holders[y];
        if (a == b || fa == fb || share_a_tet(c[a], c[b])) continue;
        pairs.emplace_back(std::min(a, b), std::max(a, b));
      }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> candidate_conflicts(const std::vector<ElementCandidate>& candidates) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs = face_conflicts(candidates);
  for (const auto& [tet, holders] : tet_cliques(candidates))
    for (std::size_t x = 0; x < holders.size(); ++x)
      for (std::size_t y = x + 1; y < holders.size(); ++y) pairs.emplace_back(holders[x], holders[y]);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

bool selection_is_compatible(const std::vector<ElementCandidate>& candidates, const std::vector<std::size_t>& selected) {
  std::map<std::uint32_t, std::size_t> tet_owner;
  std::map<TriangleKey, FaceKey> face_at;
  for (std::size_t i : selected) {
    if (i >= candidates.size()) return false;
    for (std::uint32_t t : candidates[i].tets)
      if (!tet_owner.emplace(t, i).second) return false;
  }
  for (std::size_t i : selected)
    for (const auto& [tri, face] : candidates[i].boundary) {
      const auto [it, inserted] = face_at.emplace(tri, face);
      if (!inserted && it->second != face) return false;
    }
  return true;
}

ExactSelection select_compatible_exact(const std::vector<ElementCandidate>& candidates, const std::vector<double>& weight,
                                       double time_limit_s, const std::vector<std::size_t>& incumbent) {
  const auto start = std::chrono::steady_clock::now();
  if (weight.size() != candidates.size())
    throw Error(ErrorKind::kInvalidInput, "exact recombination: one weight per candidate is required");
  for (double w : weight)
    if (!(w >= 0) || !std::isfinite(w))
      throw Error(ErrorKind::kInvalidInput, "exact recombination: weights must be finite and non-negative");
  ExactSelection out;
  const std::size_t n = candidates.size();
  if (n == 0) {
    out.status = "no candidates";
    out.proven_optimal = true;
    return out;
  }
  CoinPackedMatrix m(false, 0, 0);
  m.setDimensions(0, static_cast<int>(n));
  for (const auto& [tet, holders] : tet_cliques(candidates)) {
    CoinPackedVector row;
    for (std::size_t i : holders) row.insert(static_cast<int>(i), 1.0);
    m.appendRow(row);
  }
  for (const auto& [a, b] : face_conflicts(candidates)) {
    CoinPackedVector row;
    row.insert(static_cast<int>(a), 1.0);
    row.insert(static_cast<int>(b), 1.0);
    m.appendRow(row);
  }
  out.conflict_rows = static_cast<std::size_t>(m.getNumRows());
  std::vector<double> col_lo(n, 0.0), col_hi(n, 1.0), obj(n);
  for (std::size_t i = 0; i < n; ++i) obj[i] = -weight[i];  // Cbc minimises
  std::vector<double> row_lo(out.conflict_rows, -COIN_DBL_MAX), row_hi(out.conflict_rows, 1.0);
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadProblem(m, col_lo.data(), col_hi.data(), obj.data(), row_lo.data(), row_hi.data());
  for (std::size_t i = 0; i < n; ++i) solver.setInteger(static_cast<int>(i));
  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.setMaximumSeconds(time_limit_s);
  model.setAllowableGap(1e-9);
  model.setAllowableFractionGap(1e-12);
  if (!incumbent.empty() && selection_is_compatible(candidates, incumbent)) {
    std::vector<double> x(n, 0.0);
    double value = 0;
    for (std::size_t i : incumbent) {
      x[i] = 1.0;
      value -= weight[i];
    }
    model.setBestSolution(x.data(), static_cast<int>(n), value, true);
  }
  model.branchAndBound();
  const double* best = model.bestSolution();
  if (best != nullptr)
    for (std::size_t i = 0; i < n; ++i)
      if (best[i] > 0.5) {
        out.selected.push_back(i);
        out.objective += weight[i];
      }
  if (!selection_is_compatible(candidates, out.selected))
    throw Error(ErrorKind::kSolver, "exact recombination: Cbc returned a selection that breaks a compatibility rule");
  out.proven_optimal = model.isProvenOptimal();
  out.bound = out.proven_optimal ? out.objective : -model.getBestPossibleObjValue();
  out.status = out.proven_optimal ? "optimal" : "time limit";
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace dcquad
