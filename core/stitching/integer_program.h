#pragma once
// The integer program behind solve_stitching(), and the exact tools that decide and solve it.
// Internal to core/stitching (and its tests, the benchmark): include it only from .cpp files.
//
//   min 1/2 sum_{j < n_obj} q_j (x_j - t_j)^2   s.t.  rows (= or >=, integer coefficients),
//   x_j >= lower_j, x_j integer.
// Thread-safety: re-entrant; each call builds its own solver objects.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dcquad::stitching_detail {

struct Row {
  std::vector<std::pair<int, std::int64_t>> terms;  // (variable, coefficient)
  std::int64_t rhs = 0;
  bool equality = true;  // false: sum >= rhs
};

struct IntegerProgram {
  std::vector<std::int64_t> lower;  // #X lower bounds (>= 0)
  std::vector<Row> rows;
  std::vector<double> target;       // #obj (the first variables carry the objective)
  std::vector<double> weight;       // #obj, > 0
  bool parity_rows = false;         // rows sum = 2 k exist: Cbc adds {0, 1/2}, Gomory and MIR cuts
};

struct ProgramSolution {
  bool feasible = false;
  bool proven_optimal = false;
  std::vector<std::int64_t> x;
  double objective = 0;  // recomputed exactly from x
  std::string status;
};

// 1/2 sum q_j (x_j - t_j)^2 at x.
double program_objective(const IntegerProgram& p, const std::vector<std::int64_t>& x);
// True when x is integral within bounds and satisfies every row exactly.
bool program_satisfied(const IntegerProgram& p, const std::vector<std::int64_t>& x);

// Exact MILP: the separable convex objective is replaced by epigraph variables above the secants
// between consecutive integers (exact at integers, below the parabola elsewhere); breakpoint ranges
// grow until the optimum lies inside them, which proves it optimal for the quadratic.
ProgramSolution solve_with_cbc(const IntegerProgram& p, double time_limit_s);
// The MIQP itself by Bonmin's B-BB (Ipopt relaxations); the reference. `incumbent` is any feasible
// point (e.g. Cbc's): its objective bounds the boxes (Ipopt needs finite ones) and is the cutoff, so
// Bonmin either finds a point at least as good or proves that none exists (then the incumbent is
// returned as proven optimal). Dependent equalities are dropped exactly (Ipopt refuses more
// equalities than variables). NLP branch and bound has a weak bound on this separable objective
// (only fixed variables count), so it proves optimality slowly beyond ~50 variables.
ProgramSolution solve_with_bonmin(const IntegerProgram& p, const ProgramSolution& incumbent, double time_limit_s);

// Exact row echelon form of an integer matrix over __int128 (unimodular row operations: gcd
// steps), with column order as given. \throw Error(kSolver) on overflow.
struct Echelon {
  std::size_t rank = 0;
  std::vector<int> pivot_columns;  // one per non-zero row, increasing
  std::vector<int> free_columns;   // the others
};
Echelon integer_echelon(const std::vector<Row>& equalities, std::size_t n_columns);

// Is there a real x >= lower with every row of `equalities` (homogeneous) satisfied? Clp's dual
// simplex; with integer data and a homogeneous system, a rational solution scales to an integer one.
bool lp_positive_feasible(const std::vector<Row>& equalities, const std::vector<std::int64_t>& lower);

}  // namespace dcquad::stitching_detail
