// solve_program(): exact reductions of the stitching integer program, then the cheapest exact
// method per independent part (see integer_program.h).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <queue>

#include <lemon/list_graph.h>
#include <lemon/matching.h>

#include "core/error.h"
#include "core/stitching/integer_program.h"

namespace dcquad::stitching_detail {
namespace {

__extension__ typedef __int128 Int;

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int v) {
    while (parent[static_cast<std::size_t>(v)] != v) {
      parent[static_cast<std::size_t>(v)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
      v = parent[static_cast<std::size_t>(v)];
    }
    return v;
  }
  // The smaller id stays the root: classes are named by their lowest variable (deterministic).
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent[static_cast<std::size_t>(b)] = a;
  }
};

// Terms with equal variables summed, zero coefficients dropped, sorted by variable.
std::vector<std::pair<int, std::int64_t>> combined(std::vector<std::pair<int, std::int64_t>> terms) {
  std::sort(terms.begin(), terms.end());
  std::vector<std::pair<int, std::int64_t>> out;
  for (const auto& t : terms) {
    if (!out.empty() && out.back().first == t.first) {
      out.back().second += t.second;
    } else {
      out.push_back(t);
    }
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const auto& t) { return t.second == 0; }), out.end());
  return out;
}

// The reduced program: one variable per class of variables tied by x_i = x_j rows.
struct Reduced {
  std::vector<std::int64_t> lower;
  std::vector<bool> has_objective;
  std::vector<double> weight, target;  // the sum of the members' parabolas: weight sum, weighted mean target
  std::vector<Row> rows;
  std::vector<int> class_of;           // original variable -> reduced variable
  std::vector<std::int64_t> multiple_of;  // x_original = multiple_of * x_reduced
};

double parabola(const Reduced& r, std::size_t j, double x) {
  const double d = x - r.target[j];
  return 0.5 * r.weight[j] * d * d;
}

bool row_holds(const Row& row, const std::vector<std::int64_t>& x) {
  Int s = 0;
  for (const auto& [v, c] : row.terms) s += static_cast<Int>(c) * x[static_cast<std::size_t>(v)];
  return row.equality ? s == row.rhs : s >= row.rhs;
}

// Weighted union-find: every variable is a positive integer multiple of its class's root,
// x_v = multiple(v) * x_root, so that integer roots give integer variables and back.
struct MultipleFind {
  std::vector<int> parent;
  std::vector<std::int64_t> multiple;  // x_v = multiple[v] * x_parent[v]
  explicit MultipleFind(std::size_t n) : parent(n), multiple(n, 1) { std::iota(parent.begin(), parent.end(), 0); }
  std::pair<int, std::int64_t> find(int v) {
    std::int64_t m = 1;
    int u = v;
    while (parent[static_cast<std::size_t>(u)] != u) {
      m *= multiple[static_cast<std::size_t>(u)];
      u = parent[static_cast<std::size_t>(u)];
    }
    parent[static_cast<std::size_t>(v)] = u;  // compress the path of v
    multiple[static_cast<std::size_t>(v)] = m;
    return {u, m};
  }
};

// c_a x_a + c_b x_b = 0 with opposite signs: x_a / x_b = -c_b / c_a. Merged when one root is an
// integer multiple of the other (then no integer point is lost); true when merged.
bool merge_ratio(MultipleFind& mf, int a, std::int64_t ca, int b, std::int64_t cb) {
  if ((ca > 0) == (cb > 0)) return false;
  const auto [ra, ma] = mf.find(a);
  const auto [rb, mb] = mf.find(b);
  // root_a / root_b = (-cb * mb) / (ca * ma) = num / den, reduced.
  Int num = -static_cast<Int>(cb) * mb, den = static_cast<Int>(ca) * ma;
  if (den < 0) {
    num = -num;
    den = -den;
  }
  Int g = std::gcd(static_cast<long long>(num < 0 ? -num : num), static_cast<long long>(den));
  if (g == 0 || num <= 0) return false;
  num /= g;
  den /= g;
  if (ra == rb) return num == den;  // the row repeats the class (kept when it contradicts it)
  const Int limit = Int{1} << 40;
  if (den == 1 && num < limit) {  // root_a = num * root_b
    mf.parent[static_cast<std::size_t>(ra)] = rb;
    mf.multiple[static_cast<std::size_t>(ra)] = static_cast<std::int64_t>(num);
    return true;
  }
  if (num == 1 && den < limit) {  // root_b = den * root_a
    mf.parent[static_cast<std::size_t>(rb)] = ra;
    mf.multiple[static_cast<std::size_t>(rb)] = static_cast<std::int64_t>(den);
    return true;
  }
  return false;
}

std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

Reduced reduce(const IntegerProgram& p, bool merge, std::size_t& merged, bool& infeasible) {
  const std::size_t n = p.lower.size();
  MultipleFind mf(n);
  std::vector<bool> consumed(p.rows.size(), false);
  if (merge) {
    for (std::size_t i = 0; i < p.rows.size(); ++i) {
      const Row& row = p.rows[i];
      if (!row.equality || row.rhs != 0) continue;
      const auto t = combined(row.terms);
      if (t.size() == 2 && merge_ratio(mf, t[0].first, t[0].second, t[1].first, t[1].second)) consumed[i] = true;
    }
  }
  Reduced r;
  r.class_of.assign(n, -1);
  r.multiple_of.assign(n, 1);
  std::vector<int> root_index(n, -1);
  for (std::size_t v = 0; v < n; ++v) {
    const auto [root, m] = mf.find(static_cast<int>(v));
    if (root_index[static_cast<std::size_t>(root)] < 0) {
      root_index[static_cast<std::size_t>(root)] = static_cast<int>(r.lower.size());
      r.lower.push_back(std::numeric_limits<std::int64_t>::min());
      r.has_objective.push_back(false);
      r.weight.push_back(0);
      r.target.push_back(0);
    }
    const int c = root_index[static_cast<std::size_t>(root)];
    r.class_of[v] = c;
    r.multiple_of[v] = m;
    const auto k = static_cast<std::size_t>(c);
    // x_v = m X >= lower_v  <=>  X >= ceil(lower_v / m); 1/2 q (m X - t)^2 = 1/2 q m^2 (X - t / m)^2.
    r.lower[k] = std::max(r.lower[k], ceil_div(p.lower[v], m));
    if (v < p.target.size()) {
      const double md = static_cast<double>(m);
      r.has_objective[k] = true;
      r.target[k] += p.weight[v] * md * p.target[v];  // the weighted sum; divided below
      r.weight[k] += p.weight[v] * md * md;
    }
  }
  for (std::size_t k = 0; k < r.lower.size(); ++k)
    if (r.has_objective[k]) r.target[k] /= r.weight[k];
  merged = n - r.lower.size();
  infeasible = false;
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    if (consumed[i]) continue;
    Row row = p.rows[i];
    for (auto& t : row.terms) {
      t.second *= r.multiple_of[static_cast<std::size_t>(t.first)];
      t.first = r.class_of[static_cast<std::size_t>(t.first)];
    }
    row.terms = combined(std::move(row.terms));
    if (row.terms.empty()) {
      if (row.equality ? row.rhs != 0 : row.rhs > 0) infeasible = true;
      continue;
    }
    r.rows.push_back(std::move(row));
  }
  return r;
}

// The best integer of a variable alone: the nearer integer to the target within the bound (ties
// go up), or the bound for a variable without objective.
std::int64_t best_alone(const Reduced& r, std::size_t j) {
  if (!r.has_objective[j]) return r.lower[j];
  const auto lo = std::max<std::int64_t>(r.lower[j], static_cast<std::int64_t>(std::floor(r.target[j])));
  const auto hi = std::max<std::int64_t>(r.lower[j], lo + 1);
  return parabola(r, j, static_cast<double>(lo)) < parabola(r, j, static_cast<double>(hi)) ? lo : hi;
}

// The parity structure of a component, when it has one: every equality row is sum a_X x_X = 2 k + b
// with k an auxiliary variable (no objective, in no other row, lower bound as given) and b a
// constant (fixed counts substituted into the row).
struct ParityRows {
  std::vector<std::size_t> rows;      // component rows that are parity rows
  std::vector<int> aux;               // per parity row, its k
  std::vector<std::size_t> bound_rows;  // the >= rows
};

std::optional<ParityRows> parity_structure(const Reduced& r, const std::vector<std::size_t>& rows,
                                           const std::vector<int>& row_count) {
  ParityRows out;
  for (std::size_t i : rows) {
    const Row& row = r.rows[i];
    if (!row.equality) {
      out.bound_rows.push_back(i);
      continue;
    }
    int aux = -1;
    for (const auto& [v, c] : row.terms) {
      const auto k = static_cast<std::size_t>(v);
      if (!r.has_objective[k]) {
        if (aux >= 0 || (c != 2 && c != -2) || row_count[k] != 1) return std::nullopt;
        aux = v;
      }
    }
    if (aux < 0) return std::nullopt;
    out.rows.push_back(i);
    out.aux.push_back(aux);
  }
  if (out.rows.empty()) return std::nullopt;
  for (std::size_t i : out.bound_rows)
    for (const auto& t : r.rows[i].terms)
      if (!r.has_objective[static_cast<std::size_t>(t.first)]) return std::nullopt;
  return out;
}

// An edge of the parity graph: flipping it changes the parity of rows a and b (b may be the free
// node, which has no parity to keep).
struct TEdge {
  std::size_t a, b;
  double cost;
};

// Minimum-cost T-join (Edmonds and Johnson) of the odd nodes among `nodes` (the last one is the
// free node): shortest paths between the odd nodes (Dijkstra; costs >= 0), then a minimum-weight
// perfect matching on them and one copy of the free node each (LEMON). `chosen` gets 1 for the
// edges of the join. Returns its cost, or +inf when the parities cannot be met.
double min_t_join(std::size_t nodes, const std::vector<TEdge>& edges, const std::vector<int>& parity,
                  std::vector<int>& chosen) {
  const std::size_t free_node = nodes - 1;
  const double inf = std::numeric_limits<double>::infinity();
  chosen.assign(edges.size(), 0);
  std::vector<std::size_t> odd;
  for (std::size_t i = 0; i < free_node; ++i)
    if (parity[i]) odd.push_back(i);
  if (odd.empty()) return 0;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(nodes);  // (neighbour, edge)
  for (std::size_t e = 0; e < edges.size(); ++e) {
    adj[edges[e].a].push_back({edges[e].b, e});
    adj[edges[e].b].push_back({edges[e].a, e});
  }
  const std::size_t k = odd.size();
  std::vector<std::vector<double>> dist(k);
  std::vector<std::vector<std::ptrdiff_t>> via(k);  // predecessor edge on the shortest-path tree
  for (std::size_t s = 0; s < k; ++s) {
    auto& d = dist[s];
    auto& pe = via[s];
    d.assign(nodes, inf);
    pe.assign(nodes, -1);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    d[odd[s]] = 0;
    queue.push({0, odd[s]});
    while (!queue.empty()) {
      const auto [du, u] = queue.top();
      queue.pop();
      if (du > d[u]) continue;
      for (const auto& [w, e] : adj[u]) {
        const double dw = du + edges[e].cost;
        if (dw < d[w]) {  // strict: ties keep the first edge found (a tree, deterministic)
          queue.push({dw, w});
          d[w] = dw;
          pe[w] = static_cast<std::ptrdiff_t>(e);
        }
      }
    }
  }
  const bool free_reachable = std::any_of(dist.begin(), dist.end(), [&](const auto& d) { return d[free_node] < inf; });
  lemon::ListGraph graph;
  std::vector<lemon::ListGraph::Node> node;
  const std::size_t total = free_reachable ? 2 * k : k;
  for (std::size_t i = 0; i < total; ++i) node.push_back(graph.addNode());
  lemon::ListGraph::EdgeMap<double> weight(graph);
  double max_cost = 0;
  for (const auto& d : dist)
    for (double v : d)
      if (v < inf) max_cost = std::max(max_cost, v);
  const double shift = 2 * max_cost + 1;  // every perfect matching has total/2 edges: a shift is harmless
  std::map<int, std::pair<std::size_t, std::size_t>> pair_of_edge;  // (odd a, odd b or k: the free node)
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = a + 1; b < k; ++b) {
      if (!(dist[a][odd[b]] < inf)) continue;
      const auto e = graph.addEdge(node[a], node[b]);
      weight[e] = shift - dist[a][odd[b]];
      pair_of_edge[graph.id(e)] = {a, b};
    }
    if (free_reachable && dist[a][free_node] < inf) {
      const auto e = graph.addEdge(node[a], node[k + a]);
      weight[e] = shift - dist[a][free_node];
      pair_of_edge[graph.id(e)] = {a, k};
    }
  }
  if (free_reachable)
    for (std::size_t a = 0; a < k; ++a)
      for (std::size_t b = a + 1; b < k; ++b) weight[graph.addEdge(node[k + a], node[k + b])] = shift;
  lemon::MaxWeightedPerfectMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<double>> matching(graph, weight);
  if (!matching.run()) return inf;
  double cost = 0;
  for (std::size_t a = 0; a < k; ++a) {
    const lemon::ListGraph::Edge e = matching.matching(node[a]);  // an arc: its edge names the pair
    auto it = pair_of_edge.find(graph.id(e));
    if (it == pair_of_edge.end()) return inf;
    const auto [pa, pb] = it->second;
    if (pa != a) continue;  // each pair once, from its lower end
    const std::size_t target = pb == k ? free_node : odd[pb];
    for (std::size_t v = target; v != odd[a];) {
      const auto e2 = static_cast<std::size_t>(via[a][v]);
      chosen[e2] ^= 1;
      v = edges[e2].a == v ? edges[e2].b : edges[e2].a;
    }
  }
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (chosen[e]) cost += edges[e].cost;
  return cost;
}

// The parity rows solved exactly: with separable convex costs and only parity rows, an optimum
// moves every variable by at most one from its best value alone (a move of two keeps every parity
// and costs no less), so it is the cheapest set of unit moves that makes every odd row even. A
// variable flips the rows where its coefficient is odd: two (an edge), one (an edge to the free
// node), or more (a hyperedge, e.g. curves tied by a repeated pair). Without hyperedges this is
// one T-join. With them, branch and bound: a hyperedge is relaxed into disjoint edges that share
// its cost (every solution of the problem is one of the relaxation at the same cost, so the
// relaxed T-join is a lower bound); a relaxed optimum that takes all or none of every hyperedge's
// pieces is a solution; otherwise branch on the first split hyperedge (flipped / not flipped).
// kNotAGraph when the search exceeds its node budget (the caller gives the part to Cbc).
enum class TJoin { kSolved, kNotAGraph, kInfeasible };

TJoin solve_t_join(const Reduced& r, const ParityRows& pr, const std::vector<std::size_t>& vars,
                   std::vector<std::int64_t>& x) {
  const std::size_t m = pr.rows.size();
  const std::size_t free_node = m, nodes = m + 1;
  std::map<int, std::vector<std::size_t>> odd_rows;  // per variable, the parity rows it flips
  std::vector<int> parity(nodes, 0);
  for (std::size_t i = 0; i < m; ++i) {
    Int s = -static_cast<Int>(r.rows[pr.rows[i]].rhs);
    for (const auto& [v, c] : r.rows[pr.rows[i]].terms) {
      if (v == pr.aux[i]) continue;
      s += static_cast<Int>(c) * x[static_cast<std::size_t>(v)];
      if (c % 2 != 0) odd_rows[v].push_back(i);
    }
    parity[i] = static_cast<int>(s % 2 != 0);
  }
  struct Move {
    int var, step;
    double cost;
    std::vector<std::size_t> rows;
  };
  std::vector<Move> moves;  // graph moves first, then hyperedges
  std::vector<Move> hyper;
  for (std::size_t j : vars) {
    auto it = odd_rows.find(static_cast<int>(j));
    if (it == odd_rows.end()) continue;
    const double here = parabola(r, j, static_cast<double>(x[j]));
    double cost = parabola(r, j, static_cast<double>(x[j] + 1)) - here;
    int step = 1;
    if (x[j] - 1 >= r.lower[j]) {
      const double down = parabola(r, j, static_cast<double>(x[j] - 1)) - here;
      if (down < cost) {
        cost = down;
        step = -1;
      }
    }
    Move mv{static_cast<int>(j), step, std::max(0.0, cost), it->second};
    (mv.rows.size() <= 2 ? moves : hyper).push_back(std::move(mv));
  }
  std::vector<TEdge> base;
  for (const auto& mv : moves) base.push_back({mv.rows[0], mv.rows.size() == 2 ? mv.rows[1] : free_node, mv.cost});

  const double inf = std::numeric_limits<double>::infinity();
  double best = inf;
  std::vector<int> best_flip;  // per move then per hyperedge: 1 = flipped
  constexpr int kNodeBudget = 4000;
  int explored = 0;
  bool exhausted = false;
  // state: per hyperedge -1 undecided, 0 not flipped, 1 flipped.
  std::function<void(std::vector<int>&)> search = [&](std::vector<int>& state) {
    if (exhausted) return;
    if (++explored > kNodeBudget) {
      exhausted = true;
      return;
    }
    std::vector<int> par = parity;
    double fixed = 0;
    std::vector<TEdge> edges = base;
    std::vector<std::pair<std::size_t, std::size_t>> pieces;  // per hyperedge: [first, last) in edges
    for (std::size_t h = 0; h < hyper.size(); ++h) {
      const auto& rows = hyper[h].rows;
      const std::size_t first = edges.size();
      if (state[h] == 1) {
        fixed += hyper[h].cost;
        for (std::size_t q : rows) par[q] ^= 1;
      } else if (state[h] == -1) {
        const std::size_t n_pieces = (rows.size() + 1) / 2;
        for (std::size_t q = 0; q < rows.size(); q += 2)
          edges.push_back({rows[q], q + 1 < rows.size() ? rows[q + 1] : free_node, hyper[h].cost / n_pieces});
      }
      pieces.push_back({first, edges.size()});
    }
    std::vector<int> chosen;
    const double relaxed = min_t_join(nodes, edges, par, chosen);
    if (!(fixed + relaxed < best - 1e-12)) return;  // infeasible or no better than the incumbent
    for (std::size_t h = 0; h < hyper.size(); ++h) {
      if (state[h] != -1) continue;
      int taken = 0;
      for (std::size_t e = pieces[h].first; e < pieces[h].second; ++e) taken += chosen[e];
      const int all = static_cast<int>(pieces[h].second - pieces[h].first);
      if (taken == 0 || taken == all) continue;
      const int first_try = 2 * taken >= all ? 1 : 0;
      for (int choice : {first_try, 1 - first_try}) {
        state[h] = choice;
        search(state);
        state[h] = -1;
      }
      return;
    }
    best = fixed + relaxed;  // every hyperedge taken whole or not at all: a solution
    best_flip.assign(moves.size() + hyper.size(), 0);
    for (std::size_t e = 0; e < moves.size(); ++e) best_flip[e] = chosen[e];
    for (std::size_t h = 0; h < hyper.size(); ++h)
      best_flip[moves.size() + h] =
          state[h] == 1 || (state[h] == -1 && pieces[h].second > pieces[h].first && chosen[pieces[h].first]);
  };
  std::vector<int> state(hyper.size(), -1);
  search(state);
  if (exhausted) return TJoin::kNotAGraph;
  if (best == inf) return TJoin::kInfeasible;
  for (std::size_t e = 0; e < moves.size(); ++e)
    if (best_flip[e]) x[static_cast<std::size_t>(moves[e].var)] += moves[e].step;
  for (std::size_t h = 0; h < hyper.size(); ++h)
    if (best_flip[moves.size() + h]) x[static_cast<std::size_t>(hyper[h].var)] += hyper[h].step;
  return TJoin::kSolved;
}

// Solves the rows `active` (indices into r.rows) exactly, independent part by part, into x (the
// variables of no active row keep their best alone). False, with out.status, when infeasible.
bool solve_active(const Reduced& r, const std::vector<std::size_t>& active, const std::vector<int>& row_count,
                  const SolveProgramOptions& options, bool parity_rows, std::vector<std::int64_t>& x,
                  ProgramSolution& out) {
  const std::size_t n = r.lower.size();
  for (std::size_t j = 0; j < n; ++j) x[j] = best_alone(r, j);
  std::map<int, std::vector<std::size_t>> comp_rows, comp_vars;
  if (!options.presolve) {  // the whole program is one part
    if (!active.empty()) {
      comp_rows[0] = active;
      for (std::size_t j = 0; j < n; ++j) comp_vars[0].push_back(j);
    }
  } else {
    UnionFind uf(n);
    std::vector<bool> in_row(n, false);
    for (std::size_t i : active) {
      const auto& terms = r.rows[i].terms;
      for (const auto& t : terms) in_row[static_cast<std::size_t>(t.first)] = true;
      for (std::size_t k = 1; k < terms.size(); ++k) uf.unite(terms[0].first, terms[k].first);
    }
    for (std::size_t i : active) comp_rows[uf.find(r.rows[i].terms[0].first)].push_back(i);
    for (std::size_t j = 0; j < n; ++j)
      if (in_row[j]) comp_vars[uf.find(static_cast<int>(j))].push_back(j);
  }
  out.components = out.by_rounding = out.by_t_join = out.by_cbc = 0;
  out.proven_optimal = true;
  for (const auto& [root, rows] : comp_rows) {
    const auto& vars = comp_vars[root];
    ++out.components;
    auto all_hold = [&] {
      return std::all_of(vars.begin(), vars.end(), [&](std::size_t j) { return x[j] >= r.lower[j]; }) &&
             std::all_of(rows.begin(), rows.end(), [&](std::size_t i) { return row_holds(r.rows[i], x); });
    };
    if (options.presolve) {
      // A variable without objective that is alone in an equality row with the others fixed takes
      // the value the row gives (repeated: rows chain through such variables).
      auto settle_free = [&] {
        for (int pass = 0; pass < 4; ++pass) {
          bool changed = false;
          for (std::size_t i : rows) {
            const Row& row = r.rows[i];
            if (!row.equality) continue;
            int lone = -1, count = 0;
            for (const auto& t : row.terms)
              if (!r.has_objective[static_cast<std::size_t>(t.first)]) {
                lone = t.first;
                ++count;
              }
            if (count != 1) continue;
            Int rest = 0, coef = 0;
            for (const auto& [v, c] : row.terms) {
              if (v == lone) {
                coef = c;
              } else {
                rest += static_cast<Int>(c) * x[static_cast<std::size_t>(v)];
              }
            }
            const Int need = static_cast<Int>(row.rhs) - rest;
            if (need % coef != 0) continue;
            const auto value = static_cast<std::int64_t>(need / coef);
            if (value >= r.lower[static_cast<std::size_t>(lone)] && value != x[static_cast<std::size_t>(lone)]) {
              x[static_cast<std::size_t>(lone)] = value;
              changed = true;
            }
          }
          if (!changed) break;
        }
      };
      settle_free();
      if (all_hold()) {  // every objective variable at its own optimum, and feasible: optimal
        ++out.by_rounding;
        continue;
      }
      if (const auto pr = parity_structure(r, rows, row_count)) {
        std::vector<std::int64_t> saved(x);
        const TJoin t = solve_t_join(r, *pr, vars, x);
        if (t == TJoin::kInfeasible) {
          out.status = "infeasible (parity)";
          return false;
        }
        if (t == TJoin::kSolved) {
          settle_free();
          if (all_hold()) {  // the optimum of the parity relaxation meets the bounds: optimal
            ++out.by_t_join;
            continue;
          }
        }
        x = saved;
      }
    }
    // The part alone to Cbc (objective variables first, as IntegerProgram asks).
    ++out.by_cbc;
    std::vector<std::size_t> order;
    for (std::size_t j : vars)
      if (r.has_objective[j]) order.push_back(j);
    const std::size_t n_obj = order.size();
    for (std::size_t j : vars)
      if (!r.has_objective[j]) order.push_back(j);
    std::vector<int> local(n, -1);
    for (std::size_t i = 0; i < order.size(); ++i) local[order[i]] = static_cast<int>(i);
    IntegerProgram sub;
    sub.parity_rows = parity_rows;
    for (std::size_t j : order) sub.lower.push_back(r.lower[j]);
    for (std::size_t i = 0; i < n_obj; ++i) {
      sub.target.push_back(r.target[order[i]]);
      sub.weight.push_back(r.weight[order[i]]);
    }
    for (std::size_t i : rows) {
      Row row = r.rows[i];
      for (auto& t : row.terms) t.first = local[static_cast<std::size_t>(t.first)];
      sub.rows.push_back(std::move(row));
    }
    const ProgramSolution part = solve_with_cbc(sub, options.time_limit_s);
    if (!part.feasible) {
      out.status = part.status;
      return false;
    }
    out.proven_optimal = out.proven_optimal && part.proven_optimal;
    for (std::size_t i = 0; i < order.size(); ++i) x[order[i]] = part.x[i];
  }
  return true;
}

}  // namespace

ProgramSolution solve_program(const IntegerProgram& p, const SolveProgramOptions& options) {
  ProgramSolution out;
  bool infeasible = false;
  const Reduced r = reduce(p, options.presolve, out.merged_variables, infeasible);
  if (infeasible) {
    out.status = "infeasible (a row reduces to a contradiction)";
    return out;
  }
  const std::size_t n = r.lower.size();
  std::vector<int> row_count(n, 0);
  for (const auto& row : r.rows)
    for (const auto& t : row.terms) ++row_count[static_cast<std::size_t>(t.first)];
  // Lazy >= rows: solve with the equalities and the >= rows violated so far; a solution of that
  // relaxation that meets every row is optimal. The active set only grows, so this ends.
  std::vector<std::size_t> active;
  std::vector<bool> is_active(r.rows.size(), false);
  for (std::size_t i = 0; i < r.rows.size(); ++i)
    if (r.rows[i].equality || !options.presolve) {
      active.push_back(i);
      is_active[i] = true;
    }
  std::vector<std::int64_t> x(n);
  for (;;) {
    if (!solve_active(r, active, row_count, options, p.parity_rows, x, out)) return out;
    bool added = false;
    for (std::size_t i = 0; i < r.rows.size(); ++i)
      if (!is_active[i] && !row_holds(r.rows[i], x)) {
        active.push_back(i);
        is_active[i] = true;
        added = true;
      }
    if (!added) break;
    std::sort(active.begin(), active.end());
  }
  out.x.resize(p.lower.size());
  for (std::size_t v = 0; v < p.lower.size(); ++v) out.x[v] = r.multiple_of[v] * x[static_cast<std::size_t>(r.class_of[v])];
  if (!program_satisfied(p, out.x)) {
    throw Error(ErrorKind::kInternal, "stitching: the reduced solution violates the program");
  }
  out.feasible = true;
  out.objective = program_objective(p, out.x);
  out.status = out.proven_optimal ? "optimal" : "feasible";
  return out;
}

}  // namespace dcquad::stitching_detail
