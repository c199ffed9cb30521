// The reference solver of eq. (14): Bonmin's B-BB on the MIQP, each node an Ipopt QP.
#include <BonBonminSetup.hpp>
#include <BonCbc.hpp>
#include <BonTMINLP.hpp>

#include <cmath>

#include "core/error.h"
#include "core/stitching/integer_program.h"

namespace dcquad::stitching_detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class StitchingMiqp final : public Bonmin::TMINLP {
 public:
  StitchingMiqp(const IntegerProgram& p, std::vector<double> upper) : p_(p), upper_(std::move(upper)) {
    for (const auto& r : p_.rows) nnz_ += static_cast<Index>(r.terms.size());
  }
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    Ipopt::TNLP::IndexStyleEnum& index_style) override {
    n = static_cast<Index>(p_.lower.size());
    m = static_cast<Index>(p_.rows.size());
    nnz_jac_g = nnz_;
    nnz_h_lag = static_cast<Index>(p_.target.size());
    index_style = Ipopt::TNLP::C_STYLE;
    return true;
  }
  bool get_variables_types(Index n, VariableType* types) override {
    for (Index j = 0; j < n; ++j) types[j] = INTEGER;
    return true;
  }
  bool get_variables_linearity(Index n, Ipopt::TNLP::LinearityType* types) override {
    for (Index j = 0; j < n; ++j)
      types[j] = static_cast<std::size_t>(j) < p_.target.size() ? Ipopt::TNLP::NON_LINEAR : Ipopt::TNLP::LINEAR;
    return true;
  }
  bool get_constraints_linearity(Index m, Ipopt::TNLP::LinearityType* types) override {
    for (Index i = 0; i < m; ++i) types[i] = Ipopt::TNLP::LINEAR;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = static_cast<Number>(p_.lower[static_cast<std::size_t>(j)]);
      x_u[j] = upper_[static_cast<std::size_t>(j)];
    }
    for (Index i = 0; i < m; ++i) {
      const Row& r = p_.rows[static_cast<std::size_t>(i)];
      g_l[i] = static_cast<Number>(r.rhs);
      g_u[i] = r.equality ? static_cast<Number>(r.rhs) : 1e19;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (!init_x) return true;
    for (Index j = 0; j < n; ++j) {
      const auto u = static_cast<std::size_t>(j);
      x[j] = std::max(static_cast<double>(p_.lower[u]), u < p_.target.size() ? p_.target[u] : 1.0);
    }
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = 0;
    for (std::size_t j = 0; j < p_.target.size(); ++j) f += 0.5 * p_.weight[j] * (x[j] - p_.target[j]) * (x[j] - p_.target[j]);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    for (Index j = 0; j < n; ++j) g[j] = 0;
    for (std::size_t j = 0; j < p_.target.size(); ++j) g[j] = p_.weight[j] * (x[j] - p_.target[j]);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index i = 0; i < m; ++i) {
      g[i] = 0;
      for (const auto& [var, coef] : p_.rows[static_cast<std::size_t>(i)].terms) g[i] += static_cast<double>(coef) * x[var];
    }
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    Index k = 0;
    for (std::size_t i = 0; i < p_.rows.size(); ++i)
      for (const auto& [var, coef] : p_.rows[i].terms) {
        if (values == nullptr) {
          rows[k] = static_cast<Index>(i);
          cols[k] = var;
        } else {
          values[k] = static_cast<double>(coef);
        }
        ++k;
      }
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index, Index* rows,
              Index* cols, Number* values) override {
    for (std::size_t j = 0; j < p_.target.size(); ++j) {
      if (values == nullptr) {
        rows[j] = cols[j] = static_cast<Index>(j);
      } else {
        values[j] = obj_factor * p_.weight[j];
      }
    }
    return true;
  }
  void finalize_solution(TMINLP::SolverReturn status, Index n, const Number* x, Number) override {
    status_ = status;
    if (x != nullptr) x_.assign(x, x + n);
  }
  const BranchingInfo* branchingInfo() const override { return nullptr; }
  const SosInfo* sosConstraints() const override { return nullptr; }

  std::vector<double> x_;
  TMINLP::SolverReturn status_ = TMINLP::MINLP_ERROR;

 private:
  const IntegerProgram& p_;
  std::vector<double> upper_;
  Index nnz_ = 0;
};


// Ipopt refuses more equalities than variables: keep an independent subset (pivot columns of the
// transposed system, exact).
IntegerProgram without_dependent_rows(const IntegerProgram& p) {
  std::vector<std::size_t> eq;
  for (std::size_t i = 0; i < p.rows.size(); ++i)
    if (p.rows[i].equality) eq.push_back(i);
  if (eq.size() < p.lower.size()) return p;
  std::vector<Row> transposed(p.lower.size());
  for (std::size_t k = 0; k < eq.size(); ++k)
    for (const auto& [var, coef] : p.rows[eq[k]].terms)
      transposed[static_cast<std::size_t>(var)].terms.push_back({static_cast<int>(k), coef});
  const Echelon e = integer_echelon(transposed, eq.size());
  IntegerProgram q = p;
  q.rows.clear();
  for (int k : e.pivot_columns) q.rows.push_back(p.rows[eq[static_cast<std::size_t>(k)]]);
  for (const auto& r : p.rows)
    if (!r.equality) q.rows.push_back(r);
  return q;
}

}  // namespace

ProgramSolution solve_with_bonmin(const IntegerProgram& program, const ProgramSolution& incumbent, double time_limit_s) {
  ProgramSolution out;
  const double objective_bound = incumbent.objective;
  const IntegerProgram p = without_dependent_rows(program);
  // Bounds every optimum satisfies: 1/2 q (x - t)^2 <= objective_bound per objective variable; a
  // strip or parity variable is at most a curve count, so at most the sum of those bounds.
  std::vector<double> upper(p.lower.size());
  double sum = 0;
  for (std::size_t j = 0; j < p.target.size(); ++j) {
    upper[j] = std::max(static_cast<double>(p.lower[j]),
                        std::floor(p.target[j] + std::sqrt(2 * std::max(objective_bound, 0.0) / p.weight[j])) + 1);
    sum += upper[j];
  }
  for (std::size_t j = p.target.size(); j < p.lower.size(); ++j) upper[j] = std::max(static_cast<double>(p.lower[j]), sum + 1);
  Ipopt::SmartPtr<StitchingMiqp> miqp = new StitchingMiqp(p, std::move(upper));
  try {
    Bonmin::BonminSetup setup;
    setup.initializeOptionsAndJournalist();
    setup.options()->SetIntegerValue("bonmin.bb_log_level", 0);
    setup.options()->SetIntegerValue("bonmin.nlp_log_level", 0);
    setup.options()->SetIntegerValue("bonmin.lp_log_level", 0);
    setup.options()->SetIntegerValue("print_level", 0);
    setup.options()->SetStringValue("sb", "yes");
    // NLP branch and bound, exact for this convex MIQP. Strong branching (the default) costs two
    // Ipopt solves per candidate per node; with a tight cutoff, most-fractional dives prune at once.
    setup.options()->SetStringValue("bonmin.algorithm", "B-BB");
    setup.options()->SetStringValue("bonmin.variable_selection", "most-fractional");
    setup.options()->SetIntegerValue("bonmin.number_strong_branch", 0);
    setup.options()->SetNumericValue("bonmin.time_limit", time_limit_s);
    setup.options()->SetNumericValue("bonmin.allowable_gap", 1e-10);
    // Prune with the known feasible objective: the reference still proves nothing is lower.
    setup.options()->SetNumericValue("bonmin.cutoff", objective_bound + 1e-7 * std::max(1.0, objective_bound));
    setup.options()->SetNumericValue("bonmin.cutoff_decr", 1e-9);
    setup.options()->SetNumericValue("bonmin.allowable_fraction_gap", 1e-12);
    Ipopt::SmartPtr<Bonmin::TMINLP> base = GetRawPtr(miqp);
    setup.initialize(base);
    Bonmin::Bab bab;
    bab(setup);
    if (bab.bestSolution() == nullptr) {
      // Nothing below the cutoff: proven, the incumbent is optimal (to 1e-7 relative); or the limit.
      out = incumbent;
      out.proven_optimal = bab.mipStatus() == Bonmin::Bab::ProvenInfeasible;
      out.status = out.proven_optimal ? "optimal (nothing below the incumbent)" : "time limit (incumbent kept)";
      return out;
    }
    out.x.resize(p.lower.size());
    for (std::size_t j = 0; j < p.lower.size(); ++j) out.x[j] = std::llround(bab.bestSolution()[j]);
    out.proven_optimal = bab.mipStatus() == Bonmin::Bab::FeasibleOptimal;
  } catch (const CoinError& e) {
    throw Error(ErrorKind::kSolver, "stitching: bonmin: " + e.message());
  } catch (...) {
    throw Error(ErrorKind::kSolver, "stitching: bonmin: an NLP relaxation failed");
  }
  out.feasible = program_satisfied(p, out.x);
  if (!out.feasible) {
    out.status = "bonmin returned a solution that violates the rows";
    return out;
  }
  out.objective = program_objective(p, out.x);
  out.status = out.proven_optimal ? "optimal" : "feasible";
  return out;
}

}  // namespace dcquad::stitching_detail
