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
  // How solve_program() got there.
  std::size_t merged_variables = 0;  // variables folded into another by x_i = x_j rows
  std::size_t components = 0;        // independent parts with rows
  std::size_t by_rounding = 0;       // parts whose variables at their best alone meet every row
  std::size_t by_t_join = 0;         // parity parts solved as a minimum-cost T-join
  std::size_t by_cbc = 0;            // parts given to Cbc
};

// 1/2 sum q_j (x_j - t_j)^2 at x.
double program_objective(const IntegerProgram& p, const std::vector<std::int64_t>& x);
// True when x is integral within bounds and satisfies every row exactly.
bool program_satisfied(const IntegerProgram& p, const std::vector<std::int64_t>& x);

struct SolveProgramOptions {
  bool presolve = true;      // exact reductions and per-part methods; false: the whole program to Cbc
  double time_limit_s = 60;  // per Cbc call
};

// The program solved exactly, cheapest method first (each is exact, so the result is the optimum
// whatever the route; a time limit in Cbc is the only way to a non-proven result):
//   1. rows a x_i = b x_j merge their variables when one is an integer multiple of the other
//      (x_i = m x_j: the sum of the parabolas is a parabola in x_j, and no integer point is lost);
//   2. the >= rows enter lazily: the equalities first, then the >= rows the solution violates, until
//      it meets them all (the optimum of a relaxation that is feasible is optimal);
//      the active rows split the variables into independent parts, solved one by one;
//   3. a part whose variables, each at its own best integer, meet every row is optimal as it is;
//   4. a part whose equalities are all parity rows (sum a_j x_j = 2 k, k in that row only) is a
//      minimum-cost T-join (Edmonds-Johnson: shortest paths, then LEMON's perfect matching): the
//      optimum of the parity relaxation; optimal when it also meets the part's >= rows and bounds;
//   5. otherwise Cbc (solve_with_cbc) on the part alone.
// \throw Error(kInternal) if the assembled solution violates the program (a bug).
ProgramSolution solve_program(const IntegerProgram& p, const SolveProgramOptions& options = {});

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
