#include "core/stitching/integer_program.h"

#include <CbcModel.hpp>
#include <CglGomory.hpp>
#include <CglMixedIntegerRounding2.hpp>
#include <CglZeroHalf.hpp>
#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "core/error.h"

namespace dcquad::stitching_detail {
namespace {

__extension__ typedef __int128 Int;

Int abs128(Int v) { return v < 0 ? -v : v; }

double parabola(const IntegerProgram& p, std::size_t j, double x) {
  const double d = x - p.target[j];
  return 0.5 * p.weight[j] * d * d;
}

// Rows of the program as Osi data (row lower/upper bounds).
void add_program_rows(const IntegerProgram& p, CoinPackedMatrix& m, std::vector<double>& row_lo,
                      std::vector<double>& row_hi) {
  for (const auto& r : p.rows) {
    CoinPackedVector v;
    for (const auto& [var, coef] : r.terms) v.insert(var, static_cast<double>(coef));
    m.appendRow(v);
    row_lo.push_back(static_cast<double>(r.rhs));
    row_hi.push_back(r.equality ? static_cast<double>(r.rhs) : COIN_DBL_MAX);
  }
}

}  // namespace

double program_objective(const IntegerProgram& p, const std::vector<std::int64_t>& x) {
  double f = 0;
  for (std::size_t j = 0; j < p.target.size(); ++j) f += parabola(p, j, static_cast<double>(x[j]));
  return f;
}

bool program_satisfied(const IntegerProgram& p, const std::vector<std::int64_t>& x) {
  if (x.size() != p.lower.size()) return false;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (x[j] < p.lower[j]) return false;
  for (const auto& r : p.rows) {
    Int s = 0;
    for (const auto& [var, coef] : r.terms) s += static_cast<Int>(coef) * x[static_cast<std::size_t>(var)];
    if (r.equality ? s != r.rhs : s < r.rhs) return false;
  }
  return true;
}

Echelon integer_echelon(const std::vector<Row>& equalities, std::size_t n_columns) {
  std::vector<std::vector<Int>> a(equalities.size(), std::vector<Int>(n_columns, 0));
  for (std::size_t i = 0; i < equalities.size(); ++i)
    for (const auto& [var, coef] : equalities[i].terms) a[i][static_cast<std::size_t>(var)] += coef;
  const Int limit = static_cast<Int>(1) << 100;
  Echelon e;
  std::size_t r = 0;
  for (std::size_t c = 0; c < n_columns && r < a.size(); ++c) {
    // Euclid between rows on column c until a single row r keeps a non-zero entry.
    while (true) {
      std::size_t best = a.size();
      for (std::size_t i = r; i < a.size(); ++i)
        if (a[i][c] != 0 && (best == a.size() || abs128(a[i][c]) < abs128(a[best][c]))) best = i;
      if (best == a.size()) break;
      std::swap(a[r], a[best]);
      bool others = false;
      for (std::size_t i = r + 1; i < a.size(); ++i) {
        if (a[i][c] == 0) continue;
        const Int q = a[i][c] / a[r][c];
        for (std::size_t k = c; k < n_columns; ++k) {
          a[i][k] -= q * a[r][k];
          if (abs128(a[i][k]) > limit) throw Error(ErrorKind::kSolver, "stitching: integer elimination overflow");
        }
        others = others || a[i][c] != 0;
      }
      if (!others) break;
    }
    if (r < a.size() && a[r][c] != 0) {
      // Keep the row primitive (content 1): the homogeneous solution set is unchanged.
      Int g = 0;
      for (std::size_t k = c; k < n_columns; ++k) {
        Int x = abs128(a[r][k]), y = g;
        while (y != 0) {
          const Int t = x % y;
          x = y;
          y = t;
        }
        g = x;
      }
      if (g > 1)
        for (std::size_t k = c; k < n_columns; ++k) a[r][k] /= g;
      e.pivot_columns.push_back(static_cast<int>(c));
      ++r;
    }
  }
  e.rank = r;
  std::vector<bool> pivot(n_columns, false);
  for (int c : e.pivot_columns) pivot[static_cast<std::size_t>(c)] = true;
  for (std::size_t c = 0; c < n_columns; ++c)
    if (!pivot[c]) e.free_columns.push_back(static_cast<int>(c));
  return e;
}

bool lp_positive_feasible(const std::vector<Row>& equalities, const std::vector<std::int64_t>& lower) {
  const std::size_t n = lower.size();
  if (equalities.empty()) return true;
  CoinPackedMatrix m(false, 0, 0);
  m.setDimensions(0, static_cast<int>(n));
  std::vector<double> row_lo, row_hi;
  IntegerProgram p;
  p.rows = equalities;
  add_program_rows(p, m, row_lo, row_hi);
  std::vector<double> col_lo(n), col_hi(n, COIN_DBL_MAX), obj(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) col_lo[j] = static_cast<double>(lower[j]);
  OsiClpSolverInterface lp;
  lp.messageHandler()->setLogLevel(0);
  lp.loadProblem(m, col_lo.data(), col_hi.data(), obj.data(), row_lo.data(), row_hi.data());
  lp.initialSolve();
  if (lp.isProvenOptimal()) return true;
  if (lp.isProvenPrimalInfeasible()) return false;
  throw Error(ErrorKind::kSolver, "stitching: the positivity LP neither solved nor proved infeasible");
}

ProgramSolution solve_with_cbc(const IntegerProgram& p, double time_limit_s) {
  const std::size_t n = p.lower.size(), n_obj = p.target.size();
  // Breakpoint range [lo, hi] per objective variable; secants outside it stay below the parabola.
  std::vector<std::int64_t> lo(n_obj), hi(n_obj);
  for (std::size_t j = 0; j < n_obj; ++j) {
    lo[j] = std::max<std::int64_t>(p.lower[j], static_cast<std::int64_t>(std::floor(p.target[j])) - 2);
    hi[j] = std::max<std::int64_t>(lo[j] + 1, static_cast<std::int64_t>(std::ceil(p.target[j])) + 2);
  }
  ProgramSolution out;
  for (int round = 0; round < 32; ++round) {
    CoinPackedMatrix m(false, 0, 0);
    m.setDimensions(0, static_cast<int>(n + n_obj));
    std::vector<double> row_lo, row_hi;
    add_program_rows(p, m, row_lo, row_hi);
    for (std::size_t j = 0; j < n_obj; ++j)
      for (std::int64_t k = lo[j]; k < hi[j]; ++k) {
        const double fk = parabola(p, j, static_cast<double>(k));
        const double slope = parabola(p, j, static_cast<double>(k + 1)) - fk;
        CoinPackedVector v;  // t_j - slope x_j >= f(k) - slope k
        v.insert(static_cast<int>(n + j), 1.0);
        v.insert(static_cast<int>(j), -slope);
        m.appendRow(v);
        row_lo.push_back(fk - slope * static_cast<double>(k));
        row_hi.push_back(COIN_DBL_MAX);
      }
    std::vector<double> col_lo(n + n_obj, 0.0), col_hi(n + n_obj, COIN_DBL_MAX), obj(n + n_obj, 0.0);
    for (std::size_t j = 0; j < n; ++j) col_lo[j] = static_cast<double>(p.lower[j]);
    for (std::size_t j = 0; j < n_obj; ++j) obj[n + j] = 1.0;
    OsiClpSolverInterface solver;
    solver.messageHandler()->setLogLevel(0);
    solver.loadProblem(m, col_lo.data(), col_hi.data(), obj.data(), row_lo.data(), row_hi.data());
    for (std::size_t j = 0; j < n; ++j) solver.setInteger(static_cast<int>(j));
    CbcModel model(solver);
    // Parity rows (sum = 2 kappa[M]) are what plain branching finds hard: {0, 1/2}-cuts are exactly
    // the odd-cycle/T-join cuts they need; Gomory and MIR cuts help the strip rows.
    CglZeroHalf zero_half;
    CglGomory gomory;
    CglMixedIntegerRounding2 mir;
    if (p.parity_rows) {  // elsewhere the secant LP is nearly integral and cuts only cost time
      model.addCutGenerator(&zero_half, 1, "ZeroHalf");
      model.addCutGenerator(&gomory, 1, "Gomory");
      model.addCutGenerator(&mir, 1, "MIR");
    }
    model.setLogLevel(0);
    model.messageHandler()->setLogLevel(0);
    model.setMaximumSeconds(time_limit_s);
    model.setAllowableGap(1e-10);
    model.setAllowableFractionGap(1e-12);
    model.setDblParam(CbcModel::CbcCutoffIncrement, 1e-10);
    model.branchAndBound();
    const double* best = model.bestSolution();
    if (best == nullptr) {
      out.status = model.isProvenInfeasible() ? "infeasible" : "no solution within the time limit";
      return out;
    }
    std::vector<std::int64_t> x(n);
    for (std::size_t j = 0; j < n; ++j) x[j] = std::llround(best[j]);
    if (!program_satisfied(p, x)) {
      out.status = "cbc returned a solution that violates the rows";
      return out;
    }
    bool inside = true;
    for (std::size_t j = 0; j < n_obj; ++j) {
      if (x[j] < lo[j]) {
        lo[j] = std::max<std::int64_t>(p.lower[j], lo[j] - 2 * (lo[j] - x[j]) - 2);
        inside = false;
      }
      if (x[j] > hi[j]) {
        hi[j] = hi[j] + 2 * (x[j] - hi[j]) + 2;
        inside = false;
      }
    }
    out.feasible = true;
    out.x = x;
    out.objective = program_objective(p, x);
    out.proven_optimal = inside && model.isProvenOptimal();
    out.status = out.proven_optimal ? "optimal" : "feasible";
    if (inside || !model.isProvenOptimal()) return out;
  }
  return out;
}

}  // namespace dcquad::stitching_detail
